// Counts heap allocations in a window of a test (STYLE 11). Include in exactly one source
// file of a test binary: it replaces the global operator new/delete of that binary.
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

namespace alphred::testing {

inline std::atomic<bool> g_counting{false};
inline std::atomic<long> g_allocations{0};

// Allocations made between construction and count() (or destruction).
class AllocationWindow {
 public:
  AllocationWindow() {
    g_allocations = 0;
    g_counting = true;
  }
  ~AllocationWindow() { g_counting = false; }
  long count() const { return g_allocations.load(); }
};

}  // namespace alphred::testing

void* operator new(std::size_t size) {
  if (alphred::testing::g_counting) ++alphred::testing::g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
