#pragma once
// Drivers: rheonomic constraints that prescribe a joint's relative motion versus time.
#include "odyn/math/TimeFunction.h"
#include "odyn/multibody/Constraint.h"

namespace odyn {

/// One equation q(t) prescribed by a function of time between two markers: what every
/// driver shares (the function, the check that it is given).
class FunctionDriver : public MarkerConstraint {
 public:
  FunctionDriver(std::string name, MarkerRef markerI, MarkerRef markerJ, TimeFunctionPtr function, const char* what)
      : MarkerConstraint(std::move(name), std::move(markerI), std::move(markerJ)), function_(std::move(function)), what_(what) {}
  int numEquations() const override { return 1; }
  bool isDriver() const override { return true; }
  void initialize() override;
  /// target (the function's value) and target_rate, in rad or m.
  int numImposedValues() const override { return 2; }
  std::string imposedName(int k) const override { return k == 0 ? "target" : "target_rate"; }
  std::string imposedUnit(int k) const override;
  double imposedValue(double t, int k) const override { return k == 0 ? function_->value(t) : function_->derivative(t); }

 protected:
  TimeFunctionPtr function_;

 private:
  const char* what_;  ///< what the function gives ("angle", "displacement")
};

/// Relative rotation angle theta of marker J about marker I's h axis, measured from f_I to
/// f_J (theta = atan2(g_I.f_J, f_I.f_J)), prescribed: theta(q) - theta_d(t) = 0 (1 equation).
/// Use beside a revolute or cylindrical joint between the same markers. The angle is taken
/// as the branch nearest theta_d(t), so multi-turn drives need no stored revolution count.
class RotationDriver final : public FunctionDriver {
 public:
  RotationDriver(std::string name, MarkerRef markerI, MarkerRef markerJ, TimeFunctionPtr angle)
      : FunctionDriver(std::move(name), std::move(markerI), std::move(markerJ), std::move(angle), "angle") {}
  std::string_view kind() const override { return "rotation_driver"; }
  void evaluatePair(const BodyKinematics& ki, const BodyKinematics& kj, double t,
                    ConstraintEquations& out) const override;
  std::string equationName(int k) const override;
};

/// Relative displacement of marker J's origin along marker I's h axis, prescribed:
/// h_I . (P_J - P_I) - s_d(t) = 0 (1 equation). Use beside a translational or cylindrical joint.
class TranslationDriver final : public FunctionDriver {
 public:
  TranslationDriver(std::string name, MarkerRef markerI, MarkerRef markerJ, TimeFunctionPtr displacement)
      : FunctionDriver(std::move(name), std::move(markerI), std::move(markerJ), std::move(displacement), "displacement") {}
  std::string_view kind() const override { return "translation_driver"; }
  void evaluatePair(const BodyKinematics& ki, const BodyKinematics& kj, double t,
                    ConstraintEquations& out) const override;
  std::string equationName(int k) const override;
};

}  // namespace odyn
