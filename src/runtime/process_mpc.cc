#include "runtime/process_mpc.h"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace alphred {
namespace {

constexpr std::uint64_t kStop = std::numeric_limits<std::uint64_t>::max();
constexpr int kSpins = 2000;   // polls before the first sleep

double Now() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void Nap() {
  const timespec ts = {0, 20000};
  nanosleep(&ts, nullptr);
}

std::string NewSession() {
  static std::atomic<int> count{0};
  return "mpc" + std::to_string(getpid()) + "_" + std::to_string(count++);
}

}  // namespace

ProcessMpc::ProcessMpc(MpcUnit& unit, double answer_timeout_s)
    : unit_(unit),
      answer_timeout_s_(answer_timeout_s),
      session_(NewSession()),
      out_(std::make_unique<MpcRequestMessage>()),
      in_(std::make_unique<MpcSolution>()) {
  requests_ = std::make_unique<ipc::ShmWriter<MpcRequestMessage>>(ipc::TopicName(session_, "mpc_request"),
                                                                   kMpcRequestLayout, "MpcRequestMessage");
  std::fflush(nullptr);   // nothing buffered is written twice
  const pid_t parent = getpid();
  child_ = fork();
  if (child_ < 0) throw std::runtime_error("runtime: cannot start the MPC process (fork failed)");
  if (child_ == 0) ChildMain(unit_, session_, parent);
  try {
    solutions_ = std::make_unique<ipc::ShmReader<MpcSolution>>(ipc::TopicName(session_, "mpc_solution"),
                                                               kMpcSolutionLayout, 10.0, "MpcSolution");
  } catch (...) {
    kill(child_, SIGKILL);
    waitpid(child_, nullptr, 0);
    throw;
  }
  unit_.set_remote(this);
}

ProcessMpc::~ProcessMpc() {
  unit_.set_remote(nullptr);
  if (child_ <= 0) return;
  out_->sequence = kStop;
  requests_->Write(*out_, 0.0);
  const double end = Now() + 2.0;
  int status = 0;
  while (waitpid(child_, &status, WNOHANG) == 0) {
    if (Now() > end) {
      kill(child_, SIGKILL);
      waitpid(child_, &status, 0);
      break;
    }
    Nap();
  }
}

void ProcessMpc::Kill(double t_s) {
  if (child_ <= 0) return;
  kill(child_, SIGKILL);
  waitpid(child_, nullptr, 0);   // reaped now: the kill has happened before the next request
  killed_pid_ = child_;
  killed_s_ = t_s;
  child_ = -1;
}

void ProcessMpc::RequestPosted() {
  if (child_ <= 0) return;   // killed (a fault): the request stays unanswered
  const Mailbox<MpcRequest>& box = unit_.request();
  out_->sequence = box.sequence();
  out_->request = box.Latest();
  requests_->Write(*out_, box.stamp_s());
  const double start = Now();
  double stamp = 0.0;
  for (int polls = 0;; ++polls) {
    if (solutions_->Read(in_.get(), &stamp) == ipc::ReadStatus::kOk && in_->request_sequence == out_->sequence) break;
    if (polls < kSpins) continue;
    if ((polls & 255) == 0) {
      if (waitpid(child_, nullptr, WNOHANG) == child_) {
        child_ = -1;
        throw std::runtime_error("runtime: the MPC process died");
      }
      if (Now() - start > answer_timeout_s_) throw std::runtime_error("runtime: the MPC process did not answer in time");
    }
    Nap();
  }
  unit_.Deliver(*in_, stamp);
}

void ProcessMpc::ChildMain(MpcUnit& unit, const std::string& session, pid_t parent) {
  int code = 0;
  try {
    prctl(PR_SET_PDEATHSIG, SIGKILL);   // never outlive the run
    if (getppid() != parent) _exit(0);
    signal(SIGINT, SIG_IGN);            // the parent decides when the run ends
    signal(SIGTERM, SIG_DFL);
    ipc::ShmReader<MpcRequestMessage> requests(ipc::TopicName(session, "mpc_request"), kMpcRequestLayout, 10.0,
                                               "MpcRequestMessage");
    ipc::ShmWriter<MpcSolution> solutions(ipc::TopicName(session, "mpc_solution"), kMpcSolutionLayout, "MpcSolution");
    auto msg = std::make_unique<MpcRequestMessage>();
    std::uint64_t solved = unit.request().sequence();   // what the fork already had
    double stamp = 0.0;
    for (int polls = 0;; ++polls) {
      if (requests.Read(msg.get(), &stamp) == ipc::ReadStatus::kOk && msg->sequence != solved) {
        if (msg->sequence == kStop) break;
        const MpcSolution& s = unit.Solve(msg->request, msg->sequence);
        solutions.Write(s, msg->request.t_s);
        solved = msg->sequence;
        polls = 0;
        continue;
      }
      if (polls >= kSpins) Nap();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "alphred: MPC process: %s\n", e.what());
    code = 1;
  }
  _exit(code);   // no destructors of the parent's objects, no atexit handlers
}

}  // namespace alphred
