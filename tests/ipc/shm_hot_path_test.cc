// The transport's cycle is loads and stores only: a child process attaches, then enters
// seccomp strict mode (where any system call but read / write / _exit kills it with SIGKILL)
// and writes and reads topics 10000 times under the allocation counter. A system call in
// Write or Read would kill the child; an allocation would be counted.
#include <linux/seccomp.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <array>
#include <cstdint>

#include <gtest/gtest.h>

#include "ipc/shm_topic.h"
#include "ipc_test_util.h"
#include "../testing/allocation_counter.h"

namespace alphred::ipc {
namespace {

struct Frame {
  double t = 0;
  std::array<double, 40> x{};
};

struct Result {
  long allocations = -1;
  std::uint64_t last_read = 0;
  std::uint64_t published = 0;
};

TEST(ShmHotPath, WriteAndReadMakeNoSystemCallAndNoAllocation) {
  const std::string up = TopicName(testing::Session(), "up");
  const std::string down = TopicName(testing::Session(), "down");
  ShmWriter<Frame> parent_out(down, 1);
  Frame f;
  f.t = 3.0;
  parent_out.Write(f, 3.0);
  testing::Pipe result;
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ShmWriter<Frame> out(up, 1);
    ShmReader<Frame> in(down, 1, 1.0);
    Result r;
    Frame msg, got;
    if (prctl(PR_SET_SECCOMP, SECCOMP_MODE_STRICT) != 0) _exit(3);
    {
      alphred::testing::AllocationWindow window;
      for (int i = 0; i < 10000; ++i) {
        msg.t = i;
        msg.x[7] = 2.0 * i;
        out.Write(msg, msg.t);
        if (in.Read(&got) == ReadStatus::kOk) r.last_read = static_cast<std::uint64_t>(got.t);
      }
      r.allocations = window.count();
    }
    r.published = out.published();
    if (write(result.fd[1], &r, sizeof(r)) != static_cast<ssize_t>(sizeof(r))) syscall(SYS_exit, 4);
    syscall(SYS_exit, 0);   // glibc's _exit is exit_group, which strict mode forbids
  }
  close(result.fd[1]);
  result.fd[1] = -1;
  Result r;
  const ssize_t n = read(result.fd[0], &r, sizeof(r));
  const int status = testing::WaitChild(child);
  ASSERT_NE(status, 3) << "seccomp strict mode is not available";
  ASSERT_EQ(status, 0) << "the child was killed (137: SIGKILL, a system call in the cycle)";
  ASSERT_EQ(n, static_cast<ssize_t>(sizeof(r)));
  EXPECT_EQ(r.allocations, 0);
  EXPECT_EQ(r.published, 10000u);
  EXPECT_EQ(r.last_read, 3u);
  ShmSegment::Unlink(up);   // the child ended without destructors
}

}  // namespace
}  // namespace alphred::ipc
