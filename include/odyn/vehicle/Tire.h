#pragma once
// Tire: a force element on a wheel body. The wheel's marker `hub` is at the wheel centre
// with its z axis along the spin axis. Road: the plane z = roadHeight (global z up).
// Vertical: a spring-damper on the radial deflection R0 - rho (rho: distance from the
// centre to the road in the wheel plane), zero when the tire leaves the road. In-plane:
// Magic Formula forces from the slip of the contact point (kappa = -V_sx / V_ref,
// alpha = atan(V_cy / V_ref), V_ref = max(|V_cx|, lowSpeed)), so slip stays finite at rest;
// the zero-slip shifts fade in below lowSpeed. Inclination gamma from the wheel's pose against
// the road normal. Moments: the aligning moment about the normal, the overturning moment
// about the contact x axis, and the rolling resistance moment M_y (QSY1 = f_r ...) opposing
// the spin (smoothed through zero spin).
#include <algorithm>

#include "odyn/math/TimeFunction.h"
#include "odyn/multibody/Force.h"
#include "odyn/multibody/RollingContact.h"
#include "odyn/vehicle/MagicFormula.h"

namespace odyn {

struct TireParameters {
  MagicFormulaCoefficients mf = pacejka2006_205_60R15(0.85);
  double freeRadius = 0.3414;        ///< R0, m
  double width = 0.205;              ///< m, drawn only (the contact is a point)
  double verticalStiffness = 200e3;  ///< N/m
  double verticalDamping = 300;      ///< N s/m
  double lowSpeed = 1.0;             ///< m/s
  double roadHeight = 0.0;           ///< m, a flat road's height
  /// Road height h(x) above roadHeight along global x (a table, a bump); null: flat.
  TimeFunctionPtr roadProfile;
  /// A right-side tire: the data describe a left-side one, so the lateral outputs are
  /// mirrored, Fy(alpha) -> -Fy(-alpha) (conicity and ply-steer cancel across the axle).
  bool mirrored = false;
  /// Which way the hub marker's z axis points: to the vehicle's left (false, the ISO spin
  /// axis of a forward-rolling wheel) or to its right (true: the wheels of a part included
  /// with mirror_y). The contact x axis, the tire's forward direction, is z x n or n x z.
  bool spinAxisRight = false;
};

class Tire final : public Force, public RollingContact {
 public:
  Tire(std::string name, MarkerRef hub, TireParameters p);
  std::string_view kind() const override { return "tire"; }
  void resolveReferences(const ElementDirectory& model) override;
  void initialize() override;
  bool couplesAllBodies() const override { return false; }
  void addForces(const KinematicsView& kin, double t, ForceAccumulator& acc) const override;
  /// Vertical spring energy (J).
  double potentialEnergy(const KinematicsView& kin, double t) const override;
  /// The wheel: a cylinder of the free radius and the width about the spin axis.
  std::vector<BodyShape> visualShapes() const override;

  /// Contact quantities at the current state (for outputs and tests).
  struct Contact {
    bool inContact = false;
    double deflection = 0, rho = 0;  ///< m
    double Fz = 0, Fx = 0, Fy = 0;   ///< N, in the contact frame (x forward, y left, z up)
    double Mz = 0;                   ///< aligning moment about the road normal, N m
    double Mx = 0, My = 0;           ///< overturning (about contact x) and rolling resistance (N m)
    double kappa = 0, alpha = 0;     ///< -, rad
    double gamma = 0;                ///< inclination, rad (ISO: the top leaning to the right)
    Vec3 point = Vec3::Zero();       ///< contact point, global
    Vec3 normal = Vec3::UnitZ();     ///< road normal there
  };
  Contact contact(const KinematicsView& kin) const;
  const TireParameters& parameters() const { return p_; }
  /// The hub marker (on the wheel body; z axis = spin axis).
  const Marker& hub() const { return *hub_; }
  /// The wheel's spin for rolling without slip on its loaded radius at `velocity`.
  std::optional<std::pair<const Body*, Vec3>> rollingSpin(const KinematicsView& kin, const Vec3& velocity) const override;
  int numChannels() const override { return 10; }
  std::string channelName(int k) const override {
    static const char* const n[] = {"Fx", "Fy", "Fz", "Mz", "slip_ratio", "slip_angle", "deflection", "camber", "Mx", "My"};
    return n[k];
  }
  std::string channelUnit(int k) const override {
    static const char* const u[] = {"N", "N", "N", "N m", "-", "rad", "m", "rad", "N m", "N m"};
    return u[k];
  }
  double channelValue(const KinematicsView& kin, double, int k) const override {
    const Contact c = contact(kin);
    const double v[] = {c.Fx, c.Fy, c.Fz, c.Mz, c.kappa, c.alpha, std::max(c.deflection, 0.0), c.gamma, c.Mx, c.My};
    return v[k];
  }

 private:
  /// The contact x axis (forward) from the spin axis a and the road normal n.
  Vec3 forward(const Vec3& a, const Vec3& n) const {
    const Vec3 x = a.cross(n).normalized();
    return p_.spinAxisRight ? Vec3(-x) : x;
  }
  MarkerRef ref_;
  const Marker* hub_ = nullptr;
  TireParameters p_;
};

}  // namespace odyn
