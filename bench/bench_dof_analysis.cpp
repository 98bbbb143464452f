// The set-up's DOF analysis (rank of Phi_q, redundant rows) for chains of N bodies joined by
// spherical joints: the sparse QR rank against the dense Gram-Schmidt it replaced, side by
// side. Run: build/release/bench/odyn_bench_dof_analysis --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include "odyn/models/ReferenceModels.h"
#include "odyn/system/DofAnalysis.h"
#include "odyn/system/Evaluation.h"

using namespace odyn;

namespace {

template <DofReport (*Analyze)(const Model&, Workspace&, double)>
void run(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  auto model = models::sphericalChain(n);
  Workspace ws(*model);
  const State s = model->initialState();
  updateKinematics(*model, s.q, s.v, ws);
  evaluateConstraints(*model, 0.0, ws);
  int rank = 0;
  for (auto _ : st) {
    rank = Analyze(*model, ws, 1e-9).rank;
    benchmark::DoNotOptimize(rank);
  }
  if (rank != 3 * n) st.SkipWithError("wrong rank");
  st.counters["bodies"] = n;
  st.counters["us_per_body"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_DofSparse(benchmark::State& st) { run<analyzeDof>(st); }
void BM_DofDense(benchmark::State& st) { run<analyzeDofDense>(st); }

}  // namespace

BENCHMARK(BM_DofSparse)->Arg(10)->Arg(100)->Arg(300)->Arg(1000)->Arg(3000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DofDense)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DofDense)->Arg(300)->Iterations(1)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
