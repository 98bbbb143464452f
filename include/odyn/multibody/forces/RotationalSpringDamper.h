#pragma once
#include "odyn/multibody/Force.h"

namespace odyn {

/// Torsional spring-damper about the common h axis of a revolute's markers:
/// torque on body j about h_I is -k (theta - theta0) - c thetadot, the reaction on body i.
/// theta = atan2(g_I.f_J, f_I.f_J) in (-pi, pi] relative to theta0 (no wind-up beyond pi).
class RotationalSpringDamper final : public MarkerPairForce {
 public:
  RotationalSpringDamper(std::string name, MarkerRef markerI, MarkerRef markerJ, double stiffness,
                         double damping, double freeAngle = 0.0);
  std::string_view kind() const override { return "rotational_spring_damper"; }
  void initialize() override;
  void addForces(const KinematicsView& kin, double t, ForceAccumulator& acc) const override;
  double potentialEnergy(const KinematicsView& kin, double t) const override;
  /// Relative angle minus the free angle, wrapped to (-pi, pi].
  double deflection(const KinematicsView& kin) const;
  int numChannels() const override { return 1; }
  std::string channelName(int) const override { return "deflection"; }
  std::string channelUnit(int) const override { return "rad"; }
  double channelValue(const KinematicsView& kin, double, int) const override { return deflection(kin); }

 private:
  double k_, c_, theta0_;
};

}  // namespace odyn
