// Work-precision table for the integrators on Andrews' squeezer (t = 0.03 s) and Haug's
// slider-crank (t = 10 s): error against the published reference, wall time (best of 3),
// steps and function evaluations, over rtol = atol = 1e-4 .. 1e-10.
// Run: build/release/bench/odyn_work_precision > table.md
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>

#include "odyn/integrators/IdaIntegrator.h"
#include "odyn/integrators/PeceIntegrator.h"
#include "odyn/math/Rotation.h"
#include "odyn/models/ReferenceModels.h"

using namespace odyn;

namespace {

double angle(const Model& m, const State& s, const char* b) {
  const Mat3 A = rotationMatrix(s.q.segment<4>(m.findBody(b)->coordinateOffset() + 3));
  return std::atan2(A(1, 0), A(0, 0));
}

double andrewsError(const Model& m, const State& s) {
  const double p[7] = {angle(m, s, "b1"), angle(m, s, "b2"), angle(m, s, "b3"), angle(m, s, "b4"),
                       angle(m, s, "b5"), angle(m, s, "b6"), angle(m, s, "b7")};
  const double a[7] = {p[0], p[1] - p[0], p[2], p[3] - p[4], p[4], p[5] - p[6], p[6]};
  const double ref[7] = {15.81077119629904, -15.75637105984298, 0.04082224013073101, -0.5347301163226948,
                         0.5244099658805304, 0.5347301163226948, 1.048080741042263};
  double e = 0;
  for (int k = 0; k < 7; ++k) e = std::max(e, std::abs(wrapToPi(a[k] - ref[k])) / std::abs(ref[k]));
  return e;
}

double crankError(const Model& m, const State& s) {
  const double q = angle(m, s, "crank"), x = s.q[m.findBody("rod")->coordinateOffset()], p = angle(m, s, "rod");
  return std::max({std::abs(wrapToPi(q - 1.2756758487)), std::abs(x - 1.0235785590), std::abs(p + 0.4988130492)});
}

std::unique_ptr<Integrator> make(const std::string& name, const IntegratorOptions& o) {
  if (name == "pece") return std::make_unique<PeceIntegrator>(o);
  if (name == "ida-dense") return std::make_unique<IdaIntegrator>(o, LinearAlgebra::Dense);
  return std::make_unique<IdaIntegrator>(o, LinearAlgebra::Sparse);
}

}  // namespace

int main() {
  struct Problem {
    const char* name;
    std::function<std::unique_ptr<Model>()> build;
    double tEnd;
    std::function<double(const Model&, const State&)> error;
    const char* measure;
  };
  const Problem problems[] = {
      {"Andrews squeezer", models::andrewsMechanism, 0.03, andrewsError, "max relative error, 7 angles"},
      {"Haug slider-crank", models::haugSliderCrank, 10.0, crankError, "max abs error of (q, x, p) at t = 10"}};
  for (const Problem& p : problems) {
    std::printf("\n### %s (%s)\n\n", p.name, p.measure);
    std::printf("| integrator | rtol | error | wall [ms] | steps | evaluations | rejected |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    for (const char* integ : {"pece", "ida-sparse", "ida-dense"}) {
      for (double tol : {1e-4, 1e-6, 1e-8, 1e-10}) {
        double best = INFINITY, err = 0;
        RunResult last;
        for (int rep = 0; rep < 3; ++rep) {
          auto model = p.build();
          DynamicSystem sys(*model, LinearAlgebra::Sparse);
          State s = model->initialState();
          IntegratorOptions o;
          o.rtol = tol;
          o.atol = tol;
          last = make(integ, o)->run(sys, s, p.tEnd, p.tEnd, nullptr, {});
          best = std::min(best, last.wallSeconds);
          err = last.completed ? p.error(*model, s) : NAN;
        }
        std::printf("| %s | %.0e | %.2e | %.1f | %ld | %ld | %ld |\n", integ, tol, err, 1e3 * best,
                    last.stats.steps, last.stats.functionEvaluations, last.stats.rejectedSteps);
      }
    }
  }
  return 0;
}
