#pragma once
// What a run is made of besides the model, in the library so the command line, the tests
// and the language bindings build runs alike: the integrator a name stands for, its default
// tolerance, and the start (static equilibrium, rolling start) before the integration.
#include <memory>
#include <string>
#include <vector>

#include "odyn/integrators/Integrator.h"
#include "odyn/system/StaticEquilibrium.h"

namespace odyn {

/// The integrator names the model files and the command line accept.
const std::vector<std::string>& integratorNames();
/// "pece", "ida" (sparse KLU) or "ida-dense"; throws Error naming the known ones otherwise.
std::unique_ptr<Integrator> makeIntegrator(const std::string& name, const IntegratorOptions& options);
/// The tolerance (rtol = atol) a run gets when nobody gives one (docs/integrators.md,
/// "Default tolerances and long runs").
double defaultTolerance(const std::string& integrator);

struct StartOptions {
  bool settle = false;        ///< static equilibrium first (neutral directions allowed)
  double initialSpeed = 0.0;  ///< m/s along x: every body moving, wheels rolling (0: at rest)
};
struct StartReport {
  bool settled = false;
  StaticResult equilibrium;  ///< when settled
  bool rolling = false;
};
/// Prepares state (the model's initial one) as the options ask.
StartReport prepareStart(const Model& model, State& state, const StartOptions& options);

}  // namespace odyn
