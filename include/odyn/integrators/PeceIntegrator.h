#pragma once
// The paper's and DADS's method: Adams PECE with generalized coordinate partitioning
// (Wehage & Haug 1982). Positions are partitioned in r-p form (7 coordinates a body, the
// Euler-parameter normalisation as a constraint row; Haug 1989 ch. 11): LU with full pivoting
// of the r-p constraint Jacobian splits q into dependent u and independent w; w and wdot are
// integrated by the variable-order Adams stepper; u follows by Newton on Phi(u, w, t) = 0 and
// udot from the velocity equations. The dynamics themselves are evaluated in the cheaper
// velocity form (eq. 7) and mapped to r-p accelerations.
#include "odyn/integrators/AdamsStepper.h"
#include "odyn/integrators/Integrator.h"

namespace odyn {

class PeceIntegrator final : public Integrator {
 public:
  explicit PeceIntegrator(const IntegratorOptions& options = {}) : opt_(options) {}
  std::string name() const override { return "pece"; }
  RunResult run(DynamicSystem& system, State& state, double tEnd, double outputInterval,
                OutputSink* sink, const std::vector<EventFunction*>& events) override;

  /// Newton tolerance on the dependent coordinates' constraints (m or rad).
  static constexpr double kPositionTolerance = 1e-12;

 private:
  IntegratorOptions opt_;
};

}  // namespace odyn
