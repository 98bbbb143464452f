// Issue 12's scaling benchmark: the 3-D pendulum chain of N revolute joints
// (models::revoluteChain), 1 s from the horizontal, with PECE and IDA (sparse). Prints for
// each N the set-up time (the system's DOF analysis and the first choice of partition or
// rows), the steps, the wall time, the cost per step and per body per step, and the tip's
// largest position difference over the outputs (every 0.1 s) from a PECE run at rtol 1e-10
// (N <= 100; a self-consistency measure of the integration error, not an independent
// reference). PECE runs with the sparse coordinate partitioning and, up to N = 100, with the
// dense one beside it (issue 12's before and after in one run). Usage: odyn_chain_scaling
// [N ...] (default 10 30 50 100 300 1000); a whole-run timing: run it on an idle machine.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "odyn/integrators/IdaIntegrator.h"
#include "odyn/integrators/PeceIntegrator.h"
#include "odyn/models/ReferenceModels.h"

using namespace odyn;

namespace {

struct TipRecorder final : OutputSink {
  int offset = 0;
  std::vector<Vec3> tips;
  void output(const State& s, DynamicSystem&) override { tips.push_back(s.q.segment<3>(offset)); }
};

struct Run {
  double setup = 0, wall = 0;
  long steps = 0;
  bool completed = false;
  std::string message;
  std::vector<Vec3> tips;
};

Run runChain(int n, const std::string& which, double rtol, PartitionAlgebra partition = PartitionAlgebra::Sparse) {
  const auto model = models::revoluteChain(n);
  Run out;
  const auto t0 = std::chrono::steady_clock::now();
  DynamicSystem sys(*model, LinearAlgebra::Sparse);
  State s = model->initialState();
  sys.selectIndependentRows(0.0, s.q);
  out.setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  IntegratorOptions o;
  o.rtol = o.atol = rtol;
  o.partition = partition;
  std::unique_ptr<Integrator> integ;
  if (which == "pece") integ = std::make_unique<PeceIntegrator>(o);
  else integ = std::make_unique<IdaIntegrator>(o, LinearAlgebra::Sparse);
  TipRecorder rec;
  rec.offset = model->findBody("link" + std::to_string(n - 1))->coordinateOffset();
  const RunResult r = integ->run(sys, s, 1.0, 0.1, &rec, {});
  out.wall = r.wallSeconds;
  out.steps = r.stats.steps;
  out.completed = r.completed;
  out.message = r.message;
  out.tips = rec.tips;
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(std::atoi(argv[i]));
  if (sizes.empty()) sizes = {10, 30, 50, 100, 300, 1000};
  std::printf("%6s %-11s %6s %10s %8s %10s %12s %16s %12s\n", "N", "integ", "rtol", "set-up s", "steps", "wall s",
              "per step ms", "per body step us", "tip diff m");
  for (int n : sizes) {
    Run reference;
    if (n <= 100) reference = runChain(n, "pece", 1e-10, PartitionAlgebra::Dense);
    struct Variant {
      std::string name, integrator;
      double rtol;
      PartitionAlgebra partition;
    };
    std::vector<Variant> variants{{"pece", "pece", 1e-5, PartitionAlgebra::Sparse}};
    if (n <= 100) variants.push_back({"pece-dense", "pece", 1e-5, PartitionAlgebra::Dense});
    variants.push_back({"ida", "ida", 1e-4, PartitionAlgebra::Sparse});
    for (const Variant& v : variants) {
      const Run r = runChain(n, v.integrator, v.rtol, v.partition);
      const double rtol = v.rtol;
      double diff = NAN;
      if (!reference.tips.empty() && reference.tips.size() == r.tips.size()) {
        diff = 0;
        for (std::size_t k = 0; k < r.tips.size(); ++k) diff = std::max(diff, (r.tips[k] - reference.tips[k]).norm());
      }
      const double perStep = r.steps > 0 ? r.wall / static_cast<double>(r.steps) : NAN;
      std::printf("%6d %-11s %6.0e %10.4f %8ld %10.3f %12.4f %16.3f %12.2e%s\n", n, v.name.c_str(), rtol, r.setup, r.steps,
                  r.wall, 1e3 * perStep, 1e6 * perStep / n, diff, r.completed ? "" : ("  FAILED: " + r.message).c_str());
      std::fflush(stdout);
    }
  }
  return 0;
}
