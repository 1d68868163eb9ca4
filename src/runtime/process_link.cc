#include "runtime/process_link.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <stdexcept>

namespace alphred::process_link {

namespace {
AllocationProbe g_probe;   // set by a test before the fork, read in the children
FreeRunning g_free_running;   // set before the forks (serve --free-running), read in the children
}  // namespace

void SetFreeRunning(const FreeRunning& f) { g_free_running = f; }
const FreeRunning& free_running() { return g_free_running; }

void SleepUntilS(double t_s) {
  timespec ts;
  ts.tv_sec = static_cast<time_t>(t_s);
  ts.tv_nsec = static_cast<long>((t_s - static_cast<double>(ts.tv_sec)) * 1e9);
  if (ts.tv_nsec >= 1000000000L) {
    ts.tv_nsec -= 1000000000L;
    ++ts.tv_sec;
  }
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

void SetChildAllocationProbe(AllocationProbe probe) { g_probe = probe; }

void StartLoopAllocationCount() {
  if (g_probe.start && g_probe.count) g_probe.start();
}

std::int64_t LoopAllocations() { return g_probe.start && g_probe.count ? g_probe.count() : -1; }

double MonotonicNowS() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void Nap() {
  const timespec ts = {0, 20000};
  nanosleep(&ts, nullptr);
}

std::string NewSession(const char* prefix) {
  static std::atomic<int> count{0};
  return prefix + std::to_string(getpid()) + "_" + std::to_string(count++);
}

pid_t ForkChild(const char* what) {
  std::fflush(nullptr);
  const pid_t parent = getpid();
  const pid_t child = fork();
  if (child < 0) throw std::runtime_error(std::string("runtime: cannot start the ") + what + " process (fork failed)");
  if (child == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);   // never outlive the run
    if (getppid() != parent) _exit(0);
    signal(SIGINT, SIG_IGN);            // the parent decides when the run ends
    signal(SIGTERM, SIG_DFL);
  }
  return child;
}

void Reap(pid_t child, double grace_s) {
  if (child <= 0) return;
  const double end = MonotonicNowS() + grace_s;
  int status = 0;
  while (waitpid(child, &status, WNOHANG) == 0) {
    if (MonotonicNowS() > end) {
      kill(child, SIGKILL);
      waitpid(child, &status, 0);
      return;
    }
    Nap();
  }
}

void KillAndReap(pid_t child) {
  if (child <= 0) return;
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
}

bool ReapedDead(pid_t child) { return child > 0 && waitpid(child, nullptr, WNOHANG) == child; }

bool TopicExists(const std::string& topic) {
  const int fd = shm_open(topic.c_str(), O_RDONLY, 0);
  if (fd < 0) return false;
  close(fd);
  return true;
}

Child::Child(std::string session, std::initializer_list<const char*> child_topics) : session_(std::move(session)) {
  if (child_topics.size() > topics_.size()) throw std::logic_error("process_link::Child: more than 5 topics");
  std::size_t i = 0;
  for (const char* t : child_topics) topics_[i++] = t;
}

Child::~Child() { Stop(0.0); }

bool Child::Fork(const char* what) {
  pid_ = ForkChild(what);
  return pid_ == 0;
}

void Child::Kill(double t_s) {
  if (pid_ <= 0) return;
  KillAndReap(pid_);
  killed_pid_ = pid_;
  killed_s_ = t_s;
  pid_ = -1;
  paused_ = false;
}

void Child::Pause(bool paused) {
  if (pid_ <= 0 || paused == paused_) return;
  kill(pid_, paused ? SIGSTOP : SIGCONT);
  paused_ = paused;
}

void Child::Stop(double grace_s) {
  if (pid_ > 0) {
    if (paused_) kill(pid_, SIGCONT);
    Reap(pid_, grace_s);
    pid_ = -1;
    paused_ = false;
  }
  for (const char* topic : topics_)
    if (topic) ipc::ShmSegment::Unlink(ipc::TopicName(session_, topic));
}

void ThrowDied(const char* what) { throw std::runtime_error(std::string("runtime: the ") + what + " process died"); }

void ThrowLate(const char* what) {
  throw std::runtime_error(std::string("runtime: the ") + what + " process did not answer in time");
}

}  // namespace alphred::process_link
