// Child processes of `alphred sweep`: the runs (local executor) and the Slurm clients. No
// shell ever parses an argument (fork + execvp with an argv array).
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace alphred::app {

// Starts argv in folder `cwd` with stdin from /dev/null and stdout and stderr into `log_path`.
// The child gets SIGTERM when the sweep dies (PR_SET_PDEATHSIG), so killing the sweep never
// leaves runs behind. Returns the pid, or -1 with *error set.
pid_t StartRun(const std::vector<std::string>& argv, const std::string& cwd, const std::string& log_path,
               std::string* error);

// Exit status as a shell reports it: the code, or 128 + the signal that ended the process.
int ShellStatus(int wait_status);

struct ProgramOutput {
  int status = -1;   // ShellStatus, or -1 when the program could not be started
  std::string out, err;
};
// Runs argv to completion in `cwd` (empty: the current folder), capturing stdout and stderr.
ProgramOutput RunProgram(const std::vector<std::string>& argv, const std::string& cwd = "");

// The running binary's absolute path (/proc/self/exe), for runs started by the sweep.
std::string SelfExecutable();

}  // namespace alphred::app
