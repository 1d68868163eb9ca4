// A child process started without a shell (posix_spawnp with an argv array, so no argument is
// ever parsed by /bin/sh), optionally fed through a pipe on its stdin, with stdout and stderr
// sent to files. Internal to the render module (ffmpeg for VideoWriter, gnuplot for PlotLog).
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace alphred::render {

class ChildProcess {
 public:
  struct Options {
    bool pipe_stdin = false;  // else stdin is /dev/null
    std::string stdout_path;  // empty: /dev/null
    std::string stderr_path;  // empty: /dev/null; stdout_path == stderr_path shares one file
  };

  // Starts argv[0] (looked up on PATH). Returns nothing and sets *error when it cannot be
  // started, e.g. because the program is not installed.
  static std::optional<ChildProcess> Start(const std::vector<std::string>& argv,
                                           const Options& options, std::string* error);

  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&&) = delete;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  // Closes stdin and waits, so no zombie is left behind.
  ~ChildProcess();

  // Writes all n bytes to the child's stdin. False if the child has closed it or exited:
  // SIGPIPE is held back on this thread for the write, so a dead child never kills the caller.
  bool Write(const void* data, std::size_t n);
  void CloseStdin();
  // Waits for the child: its exit code, 128 + signal number if a signal ended it, -1 if
  // waiting failed. Closes stdin first. Later calls return the same value.
  int Wait();

 private:
  ChildProcess(pid_t pid, int stdin_fd) : pid_(pid), stdin_fd_(stdin_fd) {}

  pid_t pid_;
  int stdin_fd_;
  std::optional<int> status_;
};

// True if `program` names an executable file, directly or on PATH.
bool ProgramOnPath(const std::string& program);

}  // namespace alphred::render
