#pragma once
// Drivers: rheonomic constraints that prescribe a joint's relative motion versus time.
#include "odyn/math/TimeFunction.h"
#include "odyn/multibody/Constraint.h"

namespace odyn {

/// Relative rotation angle theta of marker J about marker I's h axis, measured from f_I to
/// f_J (theta = atan2(g_I.f_J, f_I.f_J)), prescribed: theta(q) - theta_d(t) = 0 (1 equation).
/// Use beside a revolute or cylindrical joint between the same markers. The angle is taken
/// as the branch nearest theta_d(t), so multi-turn drives need no stored revolution count.
class RotationDriver final : public Constraint {
 public:
  RotationDriver(std::string name, MarkerRef markerI, MarkerRef markerJ, TimeFunctionPtr angle);
  std::string_view kind() const override { return "rotation_driver"; }
  int numEquations() const override { return 1; }
  bool isDriver() const override { return true; }
  void evaluate(const BodyKinematics& ki, const BodyKinematics& kj, double t,
                ConstraintEquations& out) const override;
  std::string equationName(int k) const override;
  void initialize() override;

 private:
  TimeFunctionPtr angle_;
};

/// Relative displacement of marker J's origin along marker I's h axis, prescribed:
/// h_I . (P_J - P_I) - s_d(t) = 0 (1 equation). Use beside a translational or cylindrical joint.
class TranslationDriver final : public Constraint {
 public:
  TranslationDriver(std::string name, MarkerRef markerI, MarkerRef markerJ,
                    TimeFunctionPtr displacement);
  std::string_view kind() const override { return "translation_driver"; }
  int numEquations() const override { return 1; }
  bool isDriver() const override { return true; }
  void evaluate(const BodyKinematics& ki, const BodyKinematics& kj, double t,
                ConstraintEquations& out) const override;
  std::string equationName(int k) const override;
  void initialize() override;

 private:
  TimeFunctionPtr displacement_;
};

}  // namespace odyn
