// ALPHRED_CHECK: an always-on invariant check (not compiled out in Release, unlike assert).
// A failed check is a programming error: it throws alphred::InvariantError naming the
// expression and the source location. Loop code reports expected failures through Status.
#pragma once

#include <stdexcept>
#include <string>

namespace alphred {

class InvariantError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void FailCheck(const char* expr, const char* file, int line, const std::string& what);

}  // namespace alphred

#define ALPHRED_CHECK(cond, what)                                        \
  do {                                                                   \
    if (!(cond)) ::alphred::FailCheck(#cond, __FILE__, __LINE__, (what)); \
  } while (0)
