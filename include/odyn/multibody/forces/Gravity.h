#pragma once
#include <vector>

#include "odyn/multibody/Force.h"

namespace odyn {

/// Uniform gravity m g on every moving body's centre of mass (g in m/s^2, global).
class Gravity final : public Force {
 public:
  Gravity(std::string name, const Vec3& g);
  std::string_view kind() const override { return "gravity"; }
  void resolveReferences(const ElementDirectory& model) override;
  void addForces(const KinematicsView& kin, double t, ForceAccumulator& acc) const override;
  /// -sum m g . r
  double potentialEnergy(const KinematicsView& kin, double t) const override;
  const Vec3& g() const { return g_; }
  bool couplesAllBodies() const override { return false; }  // each body's weight is its own

 private:
  Vec3 g_;
  std::vector<const Body*> bodies_;
};

}  // namespace odyn
