// MuJoCo's default error handler waits on stdin and exits; ours throws MujocoError so a bad
// model or a simulator failure reaches the caller as an exception (x86-64 C code unwinds).
// Warnings are counted: a strict test fixture fails on any, `alphred run` reports them.
#pragma once

#include <stdexcept>
#include <string>

namespace alphred::sim {

class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Idempotent; installs mju_user_error and mju_user_warning.
void InstallMujocoHandlers();
int MujocoWarningCount();
std::string LastMujocoWarning();

}  // namespace alphred::sim
