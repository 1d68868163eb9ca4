// A child process that dies at start-up, after it made its first topic and before its second
// (issue 14 review: the stale one-topic segment left in /dev/shm). For each of the stack's
// child processes (estimator, MPC, controller on scenarios/mpc_trot.yaml; the planner on
// scenarios/zmp_cinder_block.yaml, whose plan and record topics come before these) with
// `runtime: {processes: true}`: the child _exit()s (no destructor removes its topic) when it
// creates its second topic; the proxy's attach must fail at once, naming the process that
// died, and the run must leave none of its shared-memory names behind.
// The failure is made by this binary's own shm_open, which the library's calls reach (the
// executable's definition interposes on libc's): in a child, creating a topic whose name
// ends with the chosen suffix exits the child; in this process, opening the child's first
// topic records its name (the reference: the segment the old code left behind).
// References: /dev/shm itself (the names there before and after) and the kernel's shm_open.
#include <dlfcn.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <set>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "../testing/shm_names.h"
#include "runtime/scenario.h"
#include "runtime/simulation.h"

namespace {

const char* g_exit_on = nullptr;    // a child creating a topic with this suffix exits
const char* g_record_on = nullptr;  // this process opening a topic with this suffix records its name
pid_t g_test_pid = 0;
char g_recorded[256] = {};

bool EndsWith(const char* name, const char* suffix) {
  const std::size_t n = std::strlen(name), m = std::strlen(suffix);
  return n >= m && std::strcmp(name + n - m, suffix) == 0;
}

}  // namespace

extern "C" int shm_open(const char* name, int oflag, mode_t mode) {
  using ShmOpen = int (*)(const char*, int, mode_t);
  static const ShmOpen real = reinterpret_cast<ShmOpen>(dlsym(RTLD_NEXT, "shm_open"));
  const bool in_child = getpid() != g_test_pid;
  if (in_child && g_exit_on && (oflag & O_CREAT) && EndsWith(name, g_exit_on)) _exit(3);
  if (!in_child && g_record_on && !(oflag & O_CREAT) && EndsWith(name, g_record_on))
    std::snprintf(g_recorded, sizeof(g_recorded), "%s", name + 1);   // without the leading '/'
  return real(name, oflag, mode);
}

namespace alphred {
namespace {

// This process's runs' names in /dev/shm (their children's topics).
std::set<std::string> NamesOfOurPid() { return testing::SharedMemoryNamesOf(getpid()); }

struct ChildCase {
  const char* process;       // in the error message: "runtime: the <process> process died"
  const char* first_topic;   // made by the child, then left behind by the old code
  const char* second_topic;  // the child exits when it creates this one
  const char* scenario = "mpc_trot.yaml";
};

class ProcessAttach : public ::testing::TestWithParam<ChildCase> {};

TEST_P(ProcessAttach, ChildDeadAfterItsFirstTopicFailsAtOnceAndLeavesNoSegment) {
  const ChildCase c = GetParam();
  Scenario s = LoadScenario(std::string(ALPHRED_SOURCE_DIR) + "/scenarios/" + c.scenario);
  s.duration_s = 0.5;
  s.runtime.processes = true;
  const std::set<std::string> before = NamesOfOurPid();
  g_test_pid = getpid();
  g_recorded[0] = '\0';
  const std::string first = std::string(".") + c.first_topic, second = std::string(".") + c.second_topic;
  g_record_on = first.c_str();
  g_exit_on = second.c_str();
  std::string error;
  try {
    Simulation sim(s);
  } catch (const std::runtime_error& e) {
    error = e.what();
  }
  g_exit_on = nullptr;
  g_record_on = nullptr;
  EXPECT_NE(error.find(std::string("the ") + c.process + " process died"), std::string::npos) << error;
  ASSERT_NE(g_recorded[0], '\0') << "the child made its first topic and this process attached to it";
  const std::set<std::string> after = NamesOfOurPid();
  EXPECT_EQ(after.count(g_recorded), 0u) << g_recorded << " left behind";
  for (const std::string& name : after) EXPECT_EQ(before.count(name), 1u) << name << " left behind";
  std::printf("%s process exited on creating '%s': \"%s\"; its '%s' (%s) removed, no name of this run in /dev/shm\n",
              c.process, c.second_topic, error.c_str(), c.first_topic, g_recorded);
}

INSTANTIATE_TEST_SUITE_P(Children, ProcessAttach,
                         ::testing::Values(ChildCase{"estimator", "estimate", "estimator_heartbeat"},
                                           ChildCase{"MPC", "mpc_solution", "mpc_heartbeat"},
                                           ChildCase{"controller", "controller_output", "controller_heartbeat"},
                                           ChildCase{"planner", "planner_output", "planner_heartbeat",
                                                     "zmp_cinder_block.yaml"}),
                         [](const ::testing::TestParamInfo<ChildCase>& i) { return std::string(i.param.second_topic); });

}  // namespace
}  // namespace alphred
