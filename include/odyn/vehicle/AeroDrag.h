#pragma once
// AeroDrag: aerodynamic drag on the vehicle body, F = -1/2 rho C_d A v_x |v_x| along the
// heading (the marker's x axis on the road plane), applied at the marker (the centre of
// pressure; at the CG it adds no pitch moment). v_x is the marker's speed along the heading;
// side wind and lift are not modelled.
#include "odyn/multibody/Force.h"

namespace odyn {

struct AeroDragParameters {
  double dragCoefficient = 0.36;  ///< C_d (Table 2)
  double frontalArea = 1.8;       ///< A, m^2 (Table 2)
  double airDensity = 1.166;      ///< rho, kg/m^3 (Table 2)
};

class AeroDrag final : public Force {
 public:
  AeroDrag(std::string name, MarkerRef marker, AeroDragParameters p);
  std::string_view kind() const override { return "aero_drag"; }
  void resolveReferences(const ElementDirectory& model) override;
  void initialize() override;
  void addForces(const KinematicsView& kin, double t, ForceAccumulator& acc) const override;
  bool couplesAllBodies() const override { return false; }
  std::vector<const Body*> coupledBodies() const override { return {m_->body}; }
  int numChannels() const override { return 2; }
  std::string channelName(int k) const override { return k == 0 ? "force" : "power"; }
  std::string channelUnit(int k) const override { return k == 0 ? "N" : "W"; }
  double channelValue(const KinematicsView& kin, double t, int k) const override;

 private:
  /// Drag force (global) and the marker's velocity.
  std::pair<Vec3, Vec3> dragAndVelocity(const KinematicsView& kin) const;
  MarkerRef ref_;
  const Marker* m_ = nullptr;
  AeroDragParameters p_;
};

}  // namespace odyn
