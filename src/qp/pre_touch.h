// Maps the pages of a freshly allocated workspace at construction: one write per page of the
// byte's own value (no object changes). Without it the first solves take a minor page fault
// per page they touch first (the active-set workspace is ~1.5 MB, ~370 pages), so a
// controller's first cycles would cost more than the later ones (docs/performance.md, issue
// 17 fourth pass).
#pragma once

#include <cstddef>

namespace alphred::qp {

inline void PreTouch(void* p, std::size_t bytes) {
  constexpr std::size_t kPage = 4096;   // the smallest x86-64 page: touches every page
  auto* b = static_cast<volatile unsigned char*>(p);
  for (std::size_t i = 0; i < bytes; i += kPage) b[i] = b[i];
  if (bytes > 0) b[bytes - 1] = b[bytes - 1];
}

}  // namespace alphred::qp
