// The evaluation path allocates nothing after warm-up (issues 11 and 12): every heap
// allocation of the process is counted (malloc, calloc, realloc and so operator new and
// Eigen's aligned allocations) around rates(), the IDA residual and whole PECE and IDA
// runs of the coupled car. A separate executable: the counting replaces glibc's allocator
// entry points for the whole process, which the sanitizers' own allocator would not allow.
// SuiteSparse's allocations (KLU) are counted apart, through its allocator hooks: SUNDIALS's
// KLU module factors afresh, with new pivots, when a refactorization's condition estimate
// falls below eps^(2/3), and KLU allocates the new factors. That is library code odyn does
// not drive; the runs report how many such allocations they made.
#include <gtest/gtest.h>

#include <execinfo.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <string>
#include <vector>

#include <SuiteSparse_config.h>

#include "odyn/integrators/Scenario.h"
#include "odyn/io/ModelFile.h"
#include "odyn/system/DaeSystem.h"
#include "odyn/system/DynamicSystem.h"
#include "odyn/system/KinematicAnalysis.h"

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
}

namespace {
std::atomic<long> allocations{0};
std::atomic<long> suiteSparseAllocations{0};
thread_local bool inSuiteSparse = false;
// ODYN_ALLOC_TRACE=1 prints the stack of every allocation counted inside a measured section
// (a tool for finding them: symbols need the executable's -rdynamic, which CMake sets).
bool tracing = false;
thread_local bool inTrace = false;
void count() {
  if (inSuiteSparse) {
    suiteSparseAllocations.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  allocations.fetch_add(1, std::memory_order_relaxed);
  if (tracing && !inTrace) {
    inTrace = true;
    void* frames[24];
    const int n = backtrace(frames, 24);
    static const char sep[] = "---- allocation\n";
    if (write(2, sep, sizeof sep - 1) < 0) {}
    backtrace_symbols_fd(frames, n, 2);
    inTrace = false;
  }
}
// Counts (and with ODYN_ALLOC_TRACE traces) the allocations while alive.
struct Measured {
  long before = allocations.load(), beforeSuiteSparse = suiteSparseAllocations.load();
  Measured() { tracing = std::getenv("ODYN_ALLOC_TRACE") != nullptr; }
  ~Measured() { tracing = false; }
  long count() const { return allocations.load() - before; }
  long suiteSparse() const { return suiteSparseAllocations.load() - beforeSuiteSparse; }
};

// SuiteSparse's allocator hooks: mark its allocations for count().
struct SuiteSparseScope {
  SuiteSparseScope() { inSuiteSparse = true; }
  ~SuiteSparseScope() { inSuiteSparse = false; }
};
void* suiteSparseMalloc(std::size_t n) {
  const SuiteSparseScope s;
  return std::malloc(n);
}
void* suiteSparseCalloc(std::size_t n, std::size_t m) {
  const SuiteSparseScope s;
  return std::calloc(n, m);
}
void* suiteSparseRealloc(void* p, std::size_t n) {
  const SuiteSparseScope s;
  return std::realloc(p, n);
}
const bool hooked = [] {
#if SUITESPARSE_MAIN_VERSION >= 7
  SuiteSparse_config_malloc_func_set(suiteSparseMalloc);
  SuiteSparse_config_calloc_func_set(suiteSparseCalloc);
  SuiteSparse_config_realloc_func_set(suiteSparseRealloc);
#else
  SuiteSparse_config.malloc_func = suiteSparseMalloc;
  SuiteSparse_config.calloc_func = suiteSparseCalloc;
  SuiteSparse_config.realloc_func = suiteSparseRealloc;
#endif
  return true;
}();
}  // namespace

extern "C" {
void* malloc(std::size_t n) {
  count();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t m) {
  count();
  return __libc_calloc(n, m);
}
void* realloc(void* p, std::size_t n) {
  count();
  return __libc_realloc(p, n);
}
}

namespace odyn {
namespace {

LoadedModel car() { return loadModelFile(std::string(ODYN_SOURCE_DIR) + "/models/vehicle14_cvt.yaml"); }

// A state of the coupled car in motion: PECE run for 0.5 s from the settled start.
State movingState(const Model& model, DynamicSystem& sys, const LoadedModel& lm) {
  State s = model.initialState();
  prepareStart(model, s, StartOptions{lm.simulation.settle, lm.simulation.initialSpeed});
  IntegratorOptions o;
  o.rtol = o.atol = 1e-6;
  makeIntegrator("pece", o)->run(sys, s, 0.5, 0.5, nullptr, {});
  return s;
}

TEST(NoAllocation, CountingWorks) {
  void* (*volatile allocate)(std::size_t) = std::malloc;  // not elided by the optimizer
  const long before = allocations.load();
  void* p = allocate(64);
  std::free(p);
  EXPECT_EQ(allocations.load() - before, 1);
}

TEST(NoAllocation, RatesOfTheCoupledCar) {
  LoadedModel lm = car();
  DynamicSystem sys(*lm.model, LinearAlgebra::Sparse);
  State s = movingState(*lm.model, sys, lm);
  Vec vdot, lambda, zdot, lambdaPt;
  for (int warm = 0; warm < 3; ++warm) sys.rates(s.t, s.q, s.v, s.z, vdot, lambda, zdot, lambdaPt);
  long per = 0;
  {
    const Measured m;
    for (int k = 0; k < 10; ++k) sys.rates(s.t + 1e-6 * k, s.q, s.v, s.z, vdot, lambda, zdot, lambdaPt);
    per = m.count() / 10;
    EXPECT_EQ(m.suiteSparse(), 0) << "KLU allocated (a fresh analysis or factorization per call)";
  }
  std::printf("rates(): %ld allocations per call\n", per);
  EXPECT_EQ(per, 0);
}

TEST(NoAllocation, IdaResidualOfTheCoupledCar) {
  LoadedModel lm = car();
  DynamicSystem sys(*lm.model, LinearAlgebra::Sparse);
  State s = movingState(*lm.model, sys, lm);
  sys.selectIndependentRows(s.t, s.q);
  DaeSystem dae(sys);
  dae.layout();
  std::vector<double> y(static_cast<std::size_t>(dae.size())), yp(y.size()), F(y.size());
  dae.consistentValues(s, y.data(), yp.data());
  for (int warm = 0; warm < 3; ++warm) dae.residual(s.t, y.data(), yp.data(), F.data());
  long per = 0;
  {
    const Measured m;
    for (int k = 0; k < 10; ++k) dae.residual(s.t, y.data(), yp.data(), F.data());
    per = m.count() / 10;
    EXPECT_EQ(m.suiteSparse(), 0) << "KLU allocated (a fresh analysis or factorization per call)";
  }
  std::printf("IDA residual: %ld allocations per call\n", per);
  EXPECT_EQ(per, 0);
}

// Steps allocate nothing: a run 0.2 s longer (hundreds of steps more, no event in between)
// allocates exactly as much as the shorter one; what both allocate is the set-up.
void expectStepsAllocateNothing(const char* integrator) {
  LoadedModel lm = car();
  long counts[2], steps[2], suiteSparse[2];
  const double ends[2] = {0.7, 0.9};
  for (int r = 0; r < 2; ++r) {
    DynamicSystem sys(*lm.model, LinearAlgebra::Sparse);
    State s = movingState(*lm.model, sys, lm);
    IntegratorOptions o;
    o.rtol = o.atol = 1e-6;
    auto integ = makeIntegrator(integrator, o);
    const Measured m;
    const RunResult res = integ->run(sys, s, ends[r], 10.0, nullptr, {});
    counts[r] = m.count();
    suiteSparse[r] = m.suiteSparse();
    steps[r] = res.stats.steps;
    ASSERT_TRUE(res.completed) << res.message;
  }
  std::printf("%s: %ld allocations in the run to %g s, %ld in the one to %g s (%ld steps more); KLU's own: %ld and %ld\n",
              integrator, counts[0], ends[0], counts[1], ends[1], steps[1] - steps[0], suiteSparse[0], suiteSparse[1]);
  ASSERT_TRUE(hooked);
  ASSERT_GT(steps[1], steps[0]);
  EXPECT_EQ(counts[1], counts[0]) << "the extra steps allocated";
  // odyn's own KLU (PECE's eq. 9) must not factor afresh in steps either; SUNDIALS's KLU
  // module (IDA) does when its pivots turn bad, which odyn does not control.
  if (std::string(integrator) == "pece") {
    EXPECT_EQ(suiteSparse[1], suiteSparse[0]) << "KLU allocated in the extra steps";
  }
}

TEST(NoAllocation, PeceStepsOfTheCoupledCar) { expectStepsAllocateNothing("pece"); }
TEST(NoAllocation, IdaStepsOfTheCoupledCar) { expectStepsAllocateNothing("ida"); }

}  // namespace
}  // namespace odyn
