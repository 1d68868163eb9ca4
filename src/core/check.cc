#include "core/check.h"

namespace alphred {

void FailCheck(const char* expr, const char* file, int line, const std::string& what) {
  throw InvariantError(std::string(file) + ":" + std::to_string(line) + ": check failed: " +
                       expr + (what.empty() ? "" : ": " + what));
}

}  // namespace alphred
