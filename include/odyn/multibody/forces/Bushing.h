#pragma once
#include "odyn/multibody/Force.h"

namespace odyn {

/// Linear 6-component bushing between markers I and J. In marker I's frame, with d the
/// displacement of P_J from P_I, theta the rotation vector of frame J relative to frame I,
/// and their rates, the load on body j is F = -K_t d - C_t d', T = -K_r theta - C_r w_rel
/// (diagonal stiffness and damping per axis); body i takes the reaction at P_J.
struct BushingParameters {
  Vec3 translationalStiffness = Vec3::Zero();  ///< N/m
  Vec3 translationalDamping = Vec3::Zero();    ///< N s/m
  Vec3 rotationalStiffness = Vec3::Zero();     ///< N m/rad
  Vec3 rotationalDamping = Vec3::Zero();       ///< N m s/rad
};

class Bushing final : public MarkerPairForce {
 public:
  Bushing(std::string name, MarkerRef markerI, MarkerRef markerJ, BushingParameters parameters);
  std::string_view kind() const override { return "bushing"; }
  void initialize() override;
  void addForces(const KinematicsView& kin, double t, ForceAccumulator& acc) const override;
  double potentialEnergy(const KinematicsView& kin, double t) const override;

 private:
  BushingParameters p_;
};

}  // namespace odyn
