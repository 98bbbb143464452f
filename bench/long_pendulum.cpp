// The IFToMM A01 pendulum run for 2000 s (about 1100 swings) with both integrators at a
// range of tolerances, against an independent minimal-coordinate solution (classical RK4 on
// theta'' = -(g/L) cos(theta) at 1e-4 s). Prints the largest position error of the bob over
// the outputs (every second), the steps and the wall time: which rtol each integrator needs
// for 1e-3 m (docs/integrators.md). Usage: odyn_long_pendulum [t_end (2000)]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "odyn/integrators/IdaIntegrator.h"
#include "odyn/integrators/PeceIntegrator.h"
#include "odyn/models/ReferenceModels.h"

using namespace odyn;

namespace {

struct Recorder final : OutputSink {
  std::vector<State> states;
  void output(const State& s, DynamicSystem&) override { states.push_back(s); }
};

// theta(t) at t = 0, 1, 2, ... tEnd s; theta from +x, released at rest at theta = 0.
std::vector<double> reference(double tEnd) {
  const double g = 9.81, h = 1e-4;
  const long perSecond = 10000;
  std::vector<double> out{0.0};
  double th = 0, w = 0;
  auto acc = [&](double x) { return -g * std::cos(x); };
  for (long s = 1; s <= static_cast<long>(tEnd); ++s) {
    for (long i = 0; i < perSecond; ++i) {
      const double k1t = w, k1w = acc(th);
      const double k2t = w + 0.5 * h * k1w, k2w = acc(th + 0.5 * h * k1t);
      const double k3t = w + 0.5 * h * k2w, k3w = acc(th + 0.5 * h * k2t);
      const double k4t = w + h * k3w, k4w = acc(th + h * k3t);
      th += h / 6 * (k1t + 2 * k2t + 2 * k3t + k4t);
      w += h / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
    }
    out.push_back(th);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const double tEnd = argc > 1 ? std::atof(argv[1]) : 2000.0;
  const std::vector<double> theta = reference(tEnd);
  std::printf("A01 pendulum, %.0f s, output every 1 s; error = max |bob - reference| (m)\n", tEnd);
  std::printf("%-10s %8s %12s %12s %10s %s\n", "integrator", "rtol", "max error", "final error", "steps", "wall s");
  for (const char* which : {"pece", "ida"}) {
    for (double rtol : {1e-6, 1e-8, 1e-9, 1e-10, 1e-12}) {
      auto model = models::simplePendulum(1.0);
      DynamicSystem sys(*model, LinearAlgebra::Sparse);
      State s = model->initialState();
      IntegratorOptions o;
      o.rtol = o.atol = rtol;
      std::unique_ptr<Integrator> integ;
      if (which[0] == 'p') integ = std::make_unique<PeceIntegrator>(o);
      else integ = std::make_unique<IdaIntegrator>(o, LinearAlgebra::Sparse);
      Recorder rec;
      const RunResult r = integ->run(sys, s, tEnd, 1.0, &rec, {});
      double worst = 0, last = 0;
      const int off = model->findBody("bob")->coordinateOffset();
      for (std::size_t k = 0; k < rec.states.size() && k < theta.size(); ++k) {
        const double dx = rec.states[k].q[off] - std::cos(theta[k]), dy = rec.states[k].q[off + 1] - std::sin(theta[k]);
        last = std::hypot(dx, dy);
        worst = std::max(worst, last);
      }
      std::printf("%-10s %8.0e %12.3e %12.3e %10ld %.2f%s\n", which, rtol, worst, last, r.stats.steps, r.wallSeconds,
                  r.completed ? "" : ("  FAILED: " + r.message).c_str());
    }
  }
  return 0;
}
