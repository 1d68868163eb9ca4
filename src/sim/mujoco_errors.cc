#include "sim/mujoco_errors.h"

#include <atomic>
#include <mutex>

#include <mujoco/mujoco.h>

namespace alphred::sim {
namespace {

std::atomic<int> g_warnings{0};
std::mutex g_mutex;
std::string g_last_warning;

void OnError(const char* msg) { throw MujocoError(std::string("MuJoCo error: ") + msg); }

void OnWarning(const char* msg) {
  g_warnings.fetch_add(1);
  std::lock_guard<std::mutex> lock(g_mutex);
  g_last_warning = msg;
}

}  // namespace

void InstallMujocoHandlers() {
  mju_user_error = OnError;
  mju_user_warning = OnWarning;
}

int MujocoWarningCount() { return g_warnings.load(); }

std::string LastMujocoWarning() {
  std::lock_guard<std::mutex> lock(g_mutex);
  return g_last_warning;
}

}  // namespace alphred::sim
