#pragma once
// Brake: a friction torque on a wheel joint, opposing the wheel's spin relative to its
// carrier. The torque capacity T_b(t) (N m, the brake input) acts as smooth Coulomb
// friction, T = -T_b tanh(w_rel / w0) about the J marker's z axis on J's body and the opposite
// on I's; below w0 (0.5 rad/s by default) it behaves as a viscous damper T_b / w0, so a braked
// car comes to rest smoothly but creeps on a slope.
#include "odyn/math/TimeFunction.h"
#include "odyn/multibody/Force.h"

namespace odyn {

class Brake final : public MarkerPairForce {
 public:
  Brake(std::string name, MarkerRef carrier, MarkerRef hub, TimeFunctionPtr capacity, double smoothingSpeed = 0.5);
  std::string_view kind() const override { return "brake"; }
  void initialize() override;
  void addForces(const KinematicsView& kin, double t, ForceAccumulator& acc) const override;
  int numChannels() const override { return 2; }
  std::string channelName(int k) const override { return k == 0 ? "torque" : "relative_spin"; }
  std::string channelUnit(int k) const override { return k == 0 ? "N m" : "rad/s"; }
  double channelValue(const KinematicsView& kin, double t, int k) const override;

 private:
  /// Torque on the hub body about the axis (N m), the axis (global) and the relative spin.
  double torque(const KinematicsView& kin, double t, Vec3& axis, double& spin) const;
  TimeFunctionPtr capacity_;
  double w0_;
};

}  // namespace odyn
