#include "odyn/integrators/Scenario.h"

#include "odyn/core/Error.h"
#include "odyn/integrators/FixedStepIntegrator.h"
#include "odyn/integrators/IdaIntegrator.h"
#include "odyn/integrators/PeceIntegrator.h"
#include "odyn/system/RollingStart.h"

namespace odyn {

const std::vector<std::string>& integratorNames() {
  static const std::vector<std::string> names{"pece", "ida", "ida-dense", "fixed"};
  return names;
}

std::unique_ptr<Integrator> makeIntegrator(const std::string& name, const IntegratorOptions& options) {
  if (name == "pece") return std::make_unique<PeceIntegrator>(options);
  if (name == "ida") return std::make_unique<IdaIntegrator>(options, LinearAlgebra::Sparse);
  if (name == "ida-dense") return std::make_unique<IdaIntegrator>(options, LinearAlgebra::Dense);
  if (name == "fixed") return std::make_unique<FixedStepIntegrator>(options);
  throw Error("unknown integrator '" + name + "' (pece, ida, ida-dense, fixed)");
}

// The fixed-step integrator has no error control: its tolerance only sets the constraint
// violation a run may show before it stops (IntegratorOptions::violationLimit).
double defaultTolerance(const std::string& integrator) {
  return integrator == "pece" || integrator == "fixed" ? 1e-9 : 1e-10;
}

StartReport prepareStart(const Model& model, State& state, const StartOptions& options) {
  StartReport report;
  if (options.settle) {
    Workspace ws(model);
    StaticOptions so;
    so.allowNeutralDirections = true;
    report.equilibrium = solveStaticEquilibrium(model, state, ws, so);
    report.settled = true;
  }
  if (options.initialSpeed != 0.0) {
    Workspace ws(model);
    rollingStart(model, state, ws, Vec3(options.initialSpeed, 0, 0));
    report.rolling = true;
  }
  return report;
}

}  // namespace odyn
