#pragma once
// WorkMeter: energy bookkeeping for the multibody side of a coupled model. One quadrature
// state per force element integrates the work that element does on the bodies,
//   W_f = int Q_f . v dt  (Q_f the element's generalized force, v = [rdot; omega'])
// so that, with the powertrain's own quadratures (engine work, clutch heat, tie losses), the
// energy balance of the whole model closes:
//   dKE_bodies + dKE_shafts + dE_compliances = W_engine + sum_f W_f - losses.
// It lives among the powertrain elements because they own the model's quadrature states,
// which both integrators advance with the rest of the state vector.
#include <vector>

#include "odyn/powertrain/PowertrainElement.h"

namespace odyn {

class Force;

class WorkMeter final : public PowertrainElement {
 public:
  /// Meters the named force elements (their number fixes the states).
  WorkMeter(std::string name, std::vector<std::string> forces);
  std::string_view kind() const override { return "work_meter"; }
  void resolveReferences(const ElementDirectory& model) override;
  int numStates() const override { return static_cast<int>(names_.size()); }
  std::string stateName(int k) const override { return names_[static_cast<std::size_t>(k)]; }
  std::string stateUnit(int) const override { return "J"; }
  bool isQuadrature(int) const override { return true; }
  double quadratureRate(const PowertrainContext& ctx, int k) const override;
  /// Power of force element k on the bodies at the context's kinematics (W).
  double power(const PowertrainContext& ctx, int k) const;

 private:
  std::vector<std::string> names_;
  std::vector<const Force*> forces_;
  int nv_ = 0;
};

}  // namespace odyn
