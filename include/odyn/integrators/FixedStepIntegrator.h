#pragma once
// A fixed-step integrator for real time and hardware in the loop (issue 13): the same
// partitioned ODE as PECE (the independent coordinates integrated, the dependent ones
// projected), advanced by the two-stage Rosenbrock W-method ROS2 of Verwer, Spee, Blom &
// Hundsdorfer (SIAM J. Sci. Comput. 20, 1999): L-stable, and of order 2 with any matrix in
// place of the Jacobian. That lets the Jacobian of the independent rates (finite
// differences) be refreshed a few columns per step, so every step costs the same: two
// evaluations, a few more for the columns, one small LU. No error control, no step-size
// search, no iterations but the projection's Newton; an event takes effect at the end of
// the step it fires in (its time is known to within a step). The stiff low-speed tire
// slip that holds PECE to 0.2 ms steps is stable at 1 ms.
//
// Runs that continue each other (a co-simulation's communication steps) keep the
// partition and the Jacobian: a run that starts where the last one ended, from the same
// state, is a warm start and costs what a step costs.
//
// IntegratorOptions::fixedStep is the step, fixedStepRefresh the steps over which the whole
// Jacobian is refreshed (a few columns a step): fewer is more accurate and costs more
// (docs/hil.md has the figures of the coupled car).
#include <memory>

#include "odyn/integrators/Integrator.h"

namespace odyn {

class FixedStepEngine;

class FixedStepIntegrator final : public Integrator {
 public:
  explicit FixedStepIntegrator(const IntegratorOptions& options = {});
  ~FixedStepIntegrator() override;
  std::string name() const override { return "fixed"; }
  RunResult run(DynamicSystem& system, State& state, double tEnd, double outputInterval,
                OutputSink* sink, const std::vector<EventFunction*>& events) override;


 private:
  IntegratorOptions opt_;
  std::unique_ptr<FixedStepEngine> engine_;  ///< kept for a warm start
};

}  // namespace odyn
