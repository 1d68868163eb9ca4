// `alphred sweep --executor slurm` against a real single-node Slurm (issue 16 acceptance 2):
// the test starts munged, slurmctld and slurmd under a temporary folder (their own key,
// socket, spool, state, pid and log files; no systemd), runs the sweep that the local
// executor also runs, compares the two results.csv without the wall-clock columns, and stops
// the daemons in every outcome: the destructor stops them, and each daemon is started with
// PR_SET_PDEATHSIG so that it gets SIGTERM even if the test process itself is killed.
//
// Skipped (with the reason printed) only where Slurm or munge is not installed
// (scripts/setup.sh installs slurm-wlm and munge) or the test is not root (SlurmUser=root).
#include <netinet/in.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "sweep_test_util.h"

namespace alphred::app_test {
namespace {

using Clock = std::chrono::steady_clock;

// Every wait of the fixture is bounded.
constexpr auto kDaemonStart = std::chrono::seconds(30);
constexpr auto kDaemonStop = std::chrono::seconds(10);

// A TCP port that nothing listens on now (the kernel's choice for port 0).
int FreePort() {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof(a);
  int port = -1;
  if (bind(s, reinterpret_cast<sockaddr*>(&a), sizeof(a)) == 0 &&
      getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) == 0)
    port = ntohs(a.sin_port);
  close(s);
  return port;
}

std::string Trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

class SingleNodeSlurm {
 public:
  // Empty when the cluster is up; else why not.
  std::string Start() {
    for (const char* p : {"munged", "mungekey", "slurmctld", "slurmd", "sbatch", "squeue", "scontrol", "sinfo"})
      if (!HaveProgram(p)) return skip_ = std::string("Slurm is not installed (no ") + p + " on PATH; scripts/setup.sh installs slurm-wlm and munge)";
    if (geteuid() != 0) return skip_ = "the single-node Slurm runs with SlurmUser=root and needs root";
    std::string tmpl = (fs::temp_directory_path() / "alphred_slurm_XXXXXX").string();
    if (!mkdtemp(tmpl.data())) return "mkdtemp failed";
    dir_ = tmpl;
    // munged insists that the folders on its socket's path are not writable by others.
    chmod(dir_.c_str(), 0755);
    for (const char* d : {"munge", "spool", "state", "log"}) fs::create_directories(dir_ / d);
    chmod((dir_ / "munge").c_str(), 0755);
    const fs::path key = dir_ / "munge" / "munge.key", socket = dir_ / "munge" / "munge.socket";
    if (Shell("mungekey -c -b 1024 -k '" + key.string() + "' 2>&1").first != 0) return "mungekey failed";
    daemons_.push_back(Spawn({"munged", "-F", "--key-file=" + key.string(), "--socket=" + socket.string(),
                              "--pid-file=" + (dir_ / "munge" / "munged.pid").string(),
                              "--log-file=" + (dir_ / "log" / "munged.log").string(),
                              "--seed-file=" + (dir_ / "munge" / "munged.seed").string()},
                             dir_ / "log" / "munged.out"));
    if (!WaitFor([&] { return fs::exists(socket); })) return "munged did not create its socket: " + Logs();

    // The node line as slurmd sees this machine; its name is the controller's host too.
    const auto [c_status, node_line] = Shell("slurmd -C 2>/dev/null | head -n 1");
    const std::string node = Trim(node_line);
    if (c_status != 0 || node.rfind("NodeName=", 0) != 0) return "slurmd -C printed '" + node + "'";
    const std::string host = node.substr(9, node.find(' ') - 9);
    const fs::path conf = dir_ / "slurm.conf";
    std::ofstream(conf) << "ClusterName=alphredtest\n"
                        << "SlurmctldHost=" << host << "\n"
                        << "SlurmctldPort=" << FreePort() << "\nSlurmdPort=" << FreePort() << "\n"
                        << "SlurmUser=root\nSlurmdUser=root\n"
                        << "AuthType=auth/munge\nCredType=cred/munge\nAuthInfo=socket=" << socket.string() << "\n"
                        << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
                        << "SchedulerType=sched/builtin\nSelectType=select/cons_tres\nSelectTypeParameters=CR_Core\n"
                        << "SchedulerParameters=sched_interval=1,sched_min_interval=0,bf_interval=1\n"
                        << "StateSaveLocation=" << (dir_ / "state").string() << "\n"
                        << "SlurmdSpoolDir=" << (dir_ / "spool").string() << "\n"
                        << "SlurmctldPidFile=" << (dir_ / "slurmctld.pid").string() << "\n"
                        << "SlurmdPidFile=" << (dir_ / "slurmd.pid").string() << "\n"
                        << "SlurmctldLogFile=" << (dir_ / "log" / "slurmctld.log").string() << "\n"
                        << "SlurmdLogFile=" << (dir_ / "log" / "slurmd.log").string() << "\n"
                        << "AccountingStorageType=accounting_storage/none\nJobCompType=jobcomp/none\n"
                        << "JobAcctGatherType=jobacct_gather/none\nMpiDefault=none\nReturnToService=2\n"
                        << "MinJobAge=2\nMaxArraySize=1001\n"
                        << node << " State=UNKNOWN\n"
                        << "PartitionName=debug Nodes=" << host << " Default=YES MaxTime=INFINITE State=UP\n";
    // Every client the test and the sweep start reads this cluster's configuration.
    setenv("SLURM_CONF", conf.c_str(), 1);
    daemons_.push_back(Spawn({"slurmctld", "-D", "-f", conf.string()}, dir_ / "log" / "slurmctld.out"));
    daemons_.push_back(Spawn({"slurmd", "-D", "-f", conf.string()}, dir_ / "log" / "slurmd.out"));
    if (!WaitFor([] { return Trim(Shell("sinfo -h -o %T 2>/dev/null").second) == "idle"; }))
      return "the node did not come up idle: " + Logs();
    return "";
  }

  // Stops the daemons (SIGTERM, then SIGKILL after kDaemonStop) and removes the folder.
  ~SingleNodeSlurm() {
    for (auto it = daemons_.rbegin(); it != daemons_.rend(); ++it) Stop(*it);
    unsetenv("SLURM_CONF");
    std::error_code ec;
    if (!dir_.empty() && !keep_) fs::remove_all(dir_, ec);
  }

  void Keep() {
    keep_ = true;
    std::fprintf(stderr, "(Slurm files kept in %s)\n", dir_.c_str());
  }
  std::string Logs() const {
    std::string s;
    for (const char* f : {"munged.out", "slurmctld.log", "slurmd.log", "slurmctld.out", "slurmd.out"})
      s += std::string("\n--- ") + f + ":\n" + ReadFile(dir_ / "log" / f).substr(0, 3000);
    return s;
  }
  const std::string& skip() const { return skip_; }

 private:
  static pid_t Spawn(const std::vector<std::string>& argv, const fs::path& log) {
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid == 0) {
      prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (getppid() != parent) _exit(127);
      const int in = open("/dev/null", O_RDONLY);
      const int out = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (in < 0 || out < 0 || dup2(in, 0) < 0 || dup2(out, 1) < 0 || dup2(out, 2) < 0) _exit(127);
      execvp(args[0], args.data());
      _exit(127);
    }
    return pid;
  }
  static void Stop(pid_t pid) {
    if (pid <= 0) return;
    kill(pid, SIGTERM);
    const auto deadline = Clock::now() + kDaemonStop;
    int status = 0;
    while (waitpid(pid, &status, WNOHANG) == 0) {
      if (Clock::now() > deadline) {
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  template <class F>
  static bool WaitFor(F ready) {
    const auto deadline = Clock::now() + kDaemonStart;
    while (Clock::now() < deadline) {
      if (ready()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return false;
  }

  fs::path dir_;
  std::vector<pid_t> daemons_;
  std::string skip_;
  bool keep_ = false;
};

class SweepSlurm : public ScratchTest {};

// The 200-run sweep of the local executor's tests, through the local executor and through
// sbatch --array on the single-node cluster (20 array tasks of 10 runs each), gives the same
// results.csv but for the wall-clock columns.
TEST_F(SweepSlurm, SameResultsAsTheLocalExecutor) {
  SingleNodeSlurm slurm;
  const std::string problem = slurm.Start();
  if (!slurm.skip().empty()) GTEST_SKIP() << slurm.skip();
  ASSERT_TRUE(problem.empty()) << problem;

  // The sweep's own bound on the wait: the 200 runs take about 20 s here.
  const std::string sweep = WriteSweep(io() / "sweep.yaml", 50, "slurm: {runs_per_task: 10, poll_s: 0.2, timeout_s: 300}\n");
  const fs::path local = dir_ / "local", cluster = dir_ / "slurm";
  const RunResult l = RunAlphred({"sweep", sweep, "--out", local.string(), "--jobs", "2"}, cwd(), io());
  ASSERT_EQ(l.exit_status, 0) << Describe(l);
  const RunResult s = RunAlphred({"sweep", sweep, "--executor", "slurm", "--out", cluster.string()}, cwd(), io());
  if (s.exit_status != 0) slurm.Keep();
  ASSERT_EQ(s.exit_status, 0) << Describe(s) << slurm.Logs();
  EXPECT_NE(s.err.find("submitted Slurm job"), std::string::npos) << Describe(s);
  EXPECT_NE(ReadFile(cluster / "slurm" / "sweep.sbatch").find("#SBATCH --array=0-19\n"), std::string::npos);
  EXPECT_NE(s.out.find("ran 200 runs (0 crashed)"), std::string::npos) << Describe(s);

  const TextTable a = WithoutWallClock(ReadTextCsv(local / "results.csv"));
  const TextTable b = WithoutWallClock(ReadTextCsv(cluster / "results.csv"));
  ASSERT_EQ(a.header, b.header);
  ASSERT_EQ(a.rows.size(), 200u);
  ASSERT_EQ(b.rows.size(), 200u);
  for (std::size_t i = 0; i < a.rows.size(); ++i) EXPECT_EQ(a.rows[i], b.rows[i]) << "run " << i;
  // The runs themselves, byte for byte (log.csv is deterministic for a scenario and seed).
  for (int i : {0, 77, 199}) {
    char dir[32];
    std::snprintf(dir, sizeof(dir), "runs/%05d", i);
    EXPECT_EQ(ReadFile(local / dir / "log.csv"), ReadFile(cluster / dir / "log.csv")) << dir;
  }
  EXPECT_EQ(ReadFile(local / "hold_rates.json"), ReadFile(cluster / "hold_rates.json"));

  // Resumable on Slurm too: a second submission finds nothing to run.
  const RunResult again = RunAlphred({"sweep", sweep, "--executor", "slurm", "--out", cluster.string()}, cwd(), io());
  ASSERT_EQ(again.exit_status, 0) << Describe(again);
  EXPECT_NE(again.out.find("ran 0 runs (0 crashed), 200 were complete"), std::string::npos) << Describe(again);
}

}  // namespace
}  // namespace alphred::app_test
