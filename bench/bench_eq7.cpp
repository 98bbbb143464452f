// Eq. 7 for chains of N bodies joined by spherical joints: evaluate the elements, fill the
// augmented matrix and factor it, dense (Eigen LU) versus sparse (KLU, fixed pattern).
// Run: build/release/bench/odyn_bench_eq7 --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include "odyn/models/ReferenceModels.h"
#include "odyn/system/AugmentedSystem.h"
#include "odyn/system/Evaluation.h"
#include "odyn/system/KinematicAnalysis.h"

using namespace odyn;

namespace {

void run(benchmark::State& st, LinearAlgebra la) {
  const int n = static_cast<int>(st.range(0));
  auto model = models::sphericalChain(n);
  Workspace ws(*model);
  State s = model->initialState();
  evaluateAll(*model, s, ws);
  auto solver = makeAugmentedSolver(la);
  solver->analyzePattern(*model, ws);
  Vec rhs(solver->size());
  for (auto _ : st) {
    evaluateAll(*model, s, ws);  // element contributions
    solver->factorize(*model, ws);
    rhs.head(model->numVelocities()) = ws.Q;
    rhs.tail(ws.numActive) = ws.gamma;
    solver->solve(rhs);
    benchmark::DoNotOptimize(rhs.data());
  }
  st.counters["bodies"] = n;
  st.counters["unknowns"] = solver->size();
  st.counters["us_per_body"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_Eq7Sparse(benchmark::State& st) { run(st, LinearAlgebra::Sparse); }
void BM_Eq7Dense(benchmark::State& st) { run(st, LinearAlgebra::Dense); }

}  // namespace

BENCHMARK(BM_Eq7Sparse)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Eq7Dense)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Eq7Dense)->Arg(1000)->Iterations(1)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
