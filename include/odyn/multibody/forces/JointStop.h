#pragma once
// JointStop: the limits of a joint's relative coordinate -- a revolute's angle about the two
// markers' common z axis, or a translational (cylindrical) joint's travel of marker j along
// marker i's z -- as one-sided spring-dampers: a suspension's bump and rebound stops, a
// robot joint's limits. Past a limit by the penetration d (d > 0), the generalized force
// pushing back into the free range is
//     F = k d^e + c step(d, onset) d',   step(d, h) = (d/h)^2 (3 - 2 d/h) for d < h, else 1,
// the contact law of Adams' IMPACT function: with onset > 0 the damping fades in over the
// first `onset` of penetration, so the force has no jump at contact. With onset = 0 and
// e = 1 it is the linear spring-damper contact, whose coefficient of restitution is
// exp(-pi zeta / sqrt(1 - zeta^2)), zeta = c / (2 sqrt(k m)) (docs/formulation.md). The
// force is not clamped: near release the damper may pull slightly, as that law does.
// Each limit's penetration is a switching function, so contact and release are events.
#include "odyn/multibody/Force.h"

namespace odyn {

struct JointStopParameters {
  bool translation = false;  ///< travel along i's z (m), else the angle about z (rad)
  double lower = -1e300, upper = 1e300;
  double stiffness = 0.0;  ///< N/m or N m/rad (per m^e or rad^e)
  double damping = 0.0;    ///< N s/m or N m s/rad
  double exponent = 1.0;   ///< e >= 1
  double onset = 0.0;      ///< penetration over which the damping fades in (m or rad)
};

class JointStop final : public MarkerPairForce {
 public:
  JointStop(std::string name, MarkerRef markerI, MarkerRef markerJ, JointStopParameters parameters);
  std::string_view kind() const override { return "joint_stop"; }
  void initialize() override;
  void addForces(const KinematicsView& kin, double t, ForceAccumulator& acc) const override;
  double potentialEnergy(const KinematicsView& kin, double t) const override;

  /// The relative coordinate (rad or m) and its rate.
  double coordinate(const KinematicsView& kin) const;
  double rate(const KinematicsView& kin) const;
  /// The stop's generalized force on j along the coordinate (positive: increasing it).
  double force(const KinematicsView& kin) const;

  int numChannels() const override { return 3; }
  std::string channelName(int k) const override;
  std::string channelUnit(int k) const override;
  double channelValue(const KinematicsView& kin, double t, int k) const override;

  /// 0: coordinate - lower, 1: upper - coordinate (negative while engaged).
  int numSwitchingFunctions() const override { return 2; }
  double switchingFunction(const KinematicsView& kin, double t, int k) const override;

 private:
  JointStopParameters p_;
};

}  // namespace odyn
