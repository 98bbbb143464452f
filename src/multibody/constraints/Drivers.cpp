#include "odyn/multibody/constraints/Drivers.h"

#include "Primitives.h"
#include "odyn/elements/ElementRegistry.h"
#include "odyn/elements/ElementDirectory.h"
#include "odyn/multibody/Body.h"
#include "odyn/multibody/Force.h"

namespace odyn {

using namespace detail;

void FunctionDriver::initialize() {
  if (!function_) fail(std::string("no ") + what_ + " function given");
}

std::string FunctionDriver::imposedUnit(int k) const {
  const bool angle = std::string_view(what_) == "angle";
  return std::string(angle ? "rad" : "m") + (k == 0 ? "" : "/s");
}

void RotationDriver::evaluatePair(const BodyKinematics& ki, const BodyKinematics& kj, double t,
                              ConstraintEquations& out) const {
  const ScalarKin th = relativeAngle(ki, markerI(), kj, markerJ());
  // The branch of theta nearest theta_d(t): stateless multi-turn driving.
  out.phi[0] = wrapToPi(th.val - function_->value(t));
  out.nu[0] = function_->derivative(t);
  out.gamma[0] = function_->secondDerivative(t) - th.ddot0;
  out.jac[0].row(0) = th.dI;
  out.jac[1].row(0) = th.dJ;
}
std::string RotationDriver::equationName(int) const { return "rotation angle"; }

void TranslationDriver::evaluatePair(const BodyKinematics& ki, const BodyKinematics& kj, double t,
                                 ConstraintEquations& out) const {
  const ScalarKin s = dot(bodyVector(ki, markerI().axisH(), true),
                          separation(ki, markerI().point, kj, markerJ().point));
  out.phi[0] = s.val - function_->value(t);
  out.nu[0] = function_->derivative(t);
  out.gamma[0] = function_->secondDerivative(t) - s.ddot0;
  out.jac[0].row(0) = s.dI;
  out.jac[1].row(0) = s.dJ;
}
std::string TranslationDriver::equationName(int) const { return "translation"; }

}  // namespace odyn

// ---- Model-file kinds ------------------------------------------------------------------
namespace odyn {

void registerDriverKinds(ElementRegistry& r) {
  // The equations measure j relative to i (Drivers.h): i is the reference, j the driven side.
  const std::vector<KeySpec> keys{{"i", KeyType::Marker, "", "", "reference marker (its z axis is the drive's axis)"},
                                  {"j", KeyType::Marker, "", "", "marker on the driven body"}};
  std::vector<KeySpec> rk = keys, tk = keys;
  rk.push_back({"function", KeyType::Function, "rad", "", "angle of j's x axis from i's about i's z axis against time"});
  tk.push_back({"function", KeyType::Function, "m", "", "displacement of j's origin along i's z axis against time"});
  r.add({"drivers", "rotation", "prescribed rotation about a revolute or cylindrical axis", rk,
         [](const ElementInput& in) {
           const MarkerRef I = in.marker("i"), J = in.marker("j");
           return makeElement<RotationDriver>(in.name(), I, J, in.function("function"));
         }});
  r.add({"drivers", "translation", "prescribed displacement along a translational or cylindrical axis", tk,
         [](const ElementInput& in) {
           const MarkerRef I = in.marker("i"), J = in.marker("j");
           return makeElement<TranslationDriver>(in.name(), I, J, in.function("function"));
         }});
}

}  // namespace odyn
