// Helpers for the two-process tests of the shared-memory transport: a unique session per
// test, a pipe to signal between parent and child, and a child that reports a status.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <string>

#include <gtest/gtest.h>

namespace alphred::ipc::testing {

// A session name no other test or run uses: the test's name and this process's pid.
inline std::string Session() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::string(info->name()) + "_" + std::to_string(getpid());
}

// A one-byte-at-a-time signal between two processes.
struct Pipe {
  int fd[2] = {-1, -1};
  Pipe() { EXPECT_EQ(pipe(fd), 0); }
  ~Pipe() {
    for (int f : fd)
      if (f >= 0) close(f);
  }
  void Send(char c) const { EXPECT_EQ(write(fd[1], &c, 1), 1); }
  // The next byte, or 0 when the writer end closed.
  char Receive() const {
    char c = 0;
    return read(fd[0], &c, 1) == 1 ? c : 0;
  }
};

// Waits for a child and returns its exit status, or 128 + the signal that killed it.
inline int WaitChild(pid_t pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

}  // namespace alphred::ipc::testing
