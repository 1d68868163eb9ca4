// The shared-memory names in /dev/shm of the runs one process started: a run's topics are
// "alphred.<unit><pid>_<k>.<topic>" (src/ipc/shm_topic.cc, process_link::NewSession; unit est,
// ctl, mpc, pln or tel). For a test's check that it leaves none behind: only its own pid's
// count, ctest -j runs other process tests beside it (tests/runtime/shm_names.py for the
// Python ones).
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <set>
#include <string>
#include <string_view>

namespace alphred::testing {

inline std::set<std::string> SharedMemoryNamesOf(pid_t pid) {
  static constexpr std::string_view kPrefix = "alphred.";
  const std::string pid_tail = std::to_string(pid) + "_";
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator("/dev/shm")) {
    const std::string name = e.path().filename().string();
    if (name.compare(0, kPrefix.size(), kPrefix) != 0) continue;
    std::size_t i = kPrefix.size();   // past the unit's letters
    while (i < name.size() && name[i] >= 'a' && name[i] <= 'z') ++i;
    if (i > kPrefix.size() && name.compare(i, pid_tail.size(), pid_tail) == 0) names.insert(name);
  }
  return names;
}

}  // namespace alphred::testing
