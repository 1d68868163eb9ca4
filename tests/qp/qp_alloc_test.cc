// Solve() allocates no heap memory (STYLE 11): this binary replaces malloc and the global
// operator new / delete with counting versions and counts over Solve() calls only.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>
#include <vector>

#include <Eigen/Core>

#include "qp/dense_solver.h"
#include "qp/qp_solver.h"
#include "qp_test_problems.h"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
// Out of line so a debugger can break on an allocation inside a counted window.
[[gnu::noinline]] void AllocationSeen() { g_allocations.fetch_add(1); }
void Count() {
  if (g_counting.load(std::memory_order_relaxed)) AllocationSeen();
}
}  // namespace

// Eigen allocates with malloc (aligned_malloc), the standard library with operator new:
// interpose both. glibc's __libc_* entry points do the actual work.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t size) {
  Count();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  Count();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  Count();
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t align, std::size_t size) {
  Count();
  return __libc_memalign(align, size);
}
void* memalign(std::size_t align, std::size_t size) {
  Count();
  return __libc_memalign(align, size);
}
int posix_memalign(void** out, std::size_t align, std::size_t size) {
  Count();
  *out = __libc_memalign(align, size);
  return *out ? 0 : 12;   // ENOMEM
}
void free(void* p) { __libc_free(p); }
}

void* operator new(std::size_t size) {
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, std::align_val_t align) {
  if (void* p = aligned_alloc(static_cast<std::size_t>(align), size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t align) { return operator new(size, align); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace alphred::qp::testing {
namespace {

long CountAllocations(StagewiseQpSolver& solver, const StagewiseQp& qp, StagewiseSolution& sol,
                      QpResult& res) {
  g_allocations = 0;
  g_counting = true;
  res = solver.Solve(qp, sol);
  g_counting = false;
  return g_allocations.load();
}

TEST(QpAllocation, CountingOperatorNewSeesAllocations) {
  // The counter itself works: operator new and an Eigen heap matrix are both seen.
  g_allocations = 0;
  g_counting = true;
  auto* v = new std::vector<int>(100);
  Eigen::MatrixXd* m = new Eigen::MatrixXd(30, 30);
  g_counting = false;
  delete v;
  delete m;
  EXPECT_GE(g_allocations.load(), 4);
}

class QpAllocation : public ::testing::TestWithParam<QpBackendKind> {};

TEST_P(QpAllocation, SolveAllocatesNothing) {
  auto solver = MakeStagewiseQpSolver(GetParam());
  auto sol = std::make_unique<StagewiseSolution>();
  int iterated = 0;
  for (const ProblemCase& c : ConformanceProblems()) {
    QpResult res;
    EXPECT_EQ(CountAllocations(*solver, *c.qp, *sol, res), 0) << c.name;
    iterated += res.iterations > 0 ? 1 : 0;
  }
  // The set covers both the unconstrained shortcut and interior-point iterations.
  EXPECT_GT(iterated, 0);
}

INSTANTIATE_TEST_SUITE_P(OurBackends, QpAllocation,
                         ::testing::Values(QpBackendKind::kRiccati, QpBackendKind::kDense),
                         [](const auto& info) { return std::string(ToString(info.param)); });

TEST(QpAllocation, DenseSolveAndCondenseAllocateNothing) {
  auto dense = std::make_unique<DenseQp>();
  auto dsol = std::make_unique<DenseSolution>();
  DenseQpSolver solver;
  for (const ProblemCase& c : ConformanceProblems()) {
    g_allocations = 0;
    g_counting = true;
    Condense(*c.qp, *dense);
    solver.Solve(*dense, *dsol);
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0) << c.name;
  }
}

}  // namespace
}  // namespace alphred::qp::testing
