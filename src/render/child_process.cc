#include "render/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>

extern char** environ;

namespace alphred::render {

std::optional<ChildProcess> ChildProcess::Start(const std::vector<std::string>& argv,
                                                const Options& options, std::string* error) {
  if (argv.empty()) {
    *error = "no program given";
    return std::nullopt;
  }
  int pipe_fds[2] = {-1, -1};
  // O_CLOEXEC keeps the write end out of this child and of every later child: a copy left
  // open elsewhere would stop the child from ever seeing end-of-file on its stdin.
  if (options.pipe_stdin && pipe2(pipe_fds, O_CLOEXEC) != 0) {
    *error = std::string("pipe: ") + std::strerror(errno);
    return std::nullopt;
  }

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (options.pipe_stdin) {
    posix_spawn_file_actions_adddup2(&actions, pipe_fds[0], STDIN_FILENO);
  } else {
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  }
  const auto out = [&](int fd, const std::string& path) {
    posix_spawn_file_actions_addopen(&actions, fd, path.empty() ? "/dev/null" : path.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
  };
  out(STDOUT_FILENO, options.stdout_path);
  if (!options.stderr_path.empty() && options.stderr_path == options.stdout_path) {
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  } else {
    out(STDERR_FILENO, options.stderr_path);
  }

  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  pid_t pid = -1;
  // glibc's posix_spawnp reports a failed exec (e.g. ENOENT) as its return value.
  const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (options.pipe_stdin) close(pipe_fds[0]);
  if (rc != 0) {
    if (options.pipe_stdin) close(pipe_fds[1]);
    *error = "cannot start '" + argv[0] + "': " + std::strerror(rc);
    return std::nullopt;
  }
  return ChildProcess(pid, options.pipe_stdin ? pipe_fds[1] : -1);
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : pid_(other.pid_), stdin_fd_(other.stdin_fd_), status_(other.status_) {
  other.pid_ = -1;
  other.stdin_fd_ = -1;
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0) Wait();
}

bool ChildProcess::Write(const void* data, std::size_t n) {
  if (stdin_fd_ < 0) return false;
  sigset_t sigpipe;
  sigemptyset(&sigpipe);
  sigaddset(&sigpipe, SIGPIPE);
  sigset_t pending;
  sigpending(&pending);
  const bool was_pending = sigismember(&pending, SIGPIPE) == 1;
  sigset_t old_mask;
  pthread_sigmask(SIG_BLOCK, &sigpipe, &old_mask);

  const auto* bytes = static_cast<const unsigned char*>(data);
  bool ok = true;
  bool broken_pipe = false;
  while (n > 0) {
    const ssize_t written = write(stdin_fd_, bytes, n);
    if (written < 0) {
      if (errno == EINTR) continue;
      broken_pipe = errno == EPIPE;
      ok = false;
      break;
    }
    bytes += written;
    n -= static_cast<std::size_t>(written);
  }
  // Consume the SIGPIPE this write raised, so unblocking does not deliver it.
  if (broken_pipe && !was_pending) {
    const timespec no_wait = {0, 0};
    sigtimedwait(&sigpipe, nullptr, &no_wait);
  }
  pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);
  return ok;
}

void ChildProcess::CloseStdin() {
  if (stdin_fd_ >= 0) {
    close(stdin_fd_);
    stdin_fd_ = -1;
  }
}

int ChildProcess::Wait() {
  CloseStdin();
  if (status_.has_value()) return *status_;
  if (pid_ <= 0) return -1;
  int wstatus = 0;
  pid_t r;
  do {
    r = waitpid(pid_, &wstatus, 0);
  } while (r < 0 && errno == EINTR);
  if (r < 0) {
    status_ = -1;
  } else if (WIFEXITED(wstatus)) {
    status_ = WEXITSTATUS(wstatus);
  } else if (WIFSIGNALED(wstatus)) {
    status_ = 128 + WTERMSIG(wstatus);
  } else {
    status_ = -1;
  }
  pid_ = -1;
  return *status_;
}

bool ProgramOnPath(const std::string& program) {
  const auto executable = [](const std::string& path) {
    struct stat st {};
    return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(path.c_str(), X_OK) == 0;
  };
  if (program.find('/') != std::string::npos) return executable(program);
  const char* path_env = std::getenv("PATH");
  const std::string path = path_env ? path_env : "/usr/bin:/bin";
  std::size_t begin = 0;
  while (begin <= path.size()) {
    std::size_t end = path.find(':', begin);
    if (end == std::string::npos) end = path.size();
    const std::string dir = end > begin ? path.substr(begin, end - begin) : ".";
    if (executable(dir + "/" + program)) return true;
    begin = end + 1;
  }
  return false;
}

}  // namespace alphred::render
