#pragma once
// AntiRollBar: a torsion bar across an axle, as the force it makes at its two drop links.
// The bar turns in bearings on the chassis (marker `mount`, whose z axis is the direction the
// links push, the chassis's vertical); its arms end at the links on the left and right
// suspension (markers `left`, `right`). Its twist is the links' relative travel along that
// axis, Delta = h . (P_left - P_right) - Delta_0, and it pushes the left link by
// f = -(k Delta + c Delta') h, the right one by -f, and the chassis by the opposite at the
// same points. This is the exact gradient of V = 1/2 k Delta^2 (no net force on the chassis,
// the roll moment on it follows from its own rotation), so it conserves energy when c = 0.
// A roll stiffness k_phi (N m/rad) at a link spacing b (m) is k = k_phi / b^2 in this form.
#include "odyn/multibody/Force.h"

namespace odyn {

struct AntiRollBarParameters {
  double stiffness = 0.0;  ///< k, N/m: force at each link per metre of relative travel
  double damping = 0.0;    ///< c, N s/m
  double restOffset = NAN; ///< Delta_0, m; NaN: the links' offset in the model file's pose (bar unloaded there)
};

class AntiRollBar final : public Force {
 public:
  AntiRollBar(std::string name, MarkerRef mount, MarkerRef left, MarkerRef right, AntiRollBarParameters p);
  std::string_view kind() const override { return "anti_roll_bar"; }
  void resolveReferences(const ElementDirectory& model) override;
  void initialize() override;
  void addForces(const KinematicsView& kin, double t, ForceAccumulator& acc) const override;
  /// 1/2 k Delta^2.
  double potentialEnergy(const KinematicsView& kin, double t) const override;
  bool couplesAllBodies() const override { return false; }
  std::vector<const Body*> coupledBodies() const override;
  /// twist Delta (m), its rate (m/s), the link force k Delta + c Delta' (N, pushing the
  /// left link down when positive).
  int numChannels() const override { return 3; }
  std::string channelName(int k) const override { return k == 0 ? "twist" : k == 1 ? "twist_rate" : "link_force"; }
  std::string channelUnit(int k) const override { return k == 0 ? "m" : k == 1 ? "m/s" : "N"; }
  double channelValue(const KinematicsView& kin, double t, int k) const override;

 private:
  struct State {
    Vec3 axis, left, right;  ///< the push direction and the link points, global
    double twist, rate;
  };
  State state(const KinematicsView& kin) const;
  MarkerRef mountRef_, leftRef_, rightRef_;
  const Marker* mount_ = nullptr;
  const Marker* left_ = nullptr;
  const Marker* right_ = nullptr;
  AntiRollBarParameters p_;
};

}  // namespace odyn
