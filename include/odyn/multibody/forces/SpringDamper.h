#pragma once
#include "odyn/math/TimeFunction.h"
#include "odyn/multibody/Force.h"

namespace odyn {

/// Translational spring-damper-actuator between the origins of markers I and J
/// (ADAMS SPRINGDAMPER / Haug's TSDA). With L = |P_J - P_I| and Ldot its rate, the tension
///   f = k (L - L0) + c Ldot + F_spring(L) + F_damper(Ldot) + F_act(t)
/// pulls the markers together when positive. The tables are optional. A bilinear damper
/// (c in rebound, Ldot > 0, and c_comp in compression) blends the two rates smoothly over
/// |Ldot| ~ 5 mm/s, c(Ldot) = c_comp + (c - c_comp)(1 + tanh(Ldot / 0.005)) / 2.
struct SpringDamperParameters {
  double stiffness = 0.0;       ///< k, N/m
  double freeLength = 0.0;      ///< L0, m
  double damping = 0.0;         ///< c, N s/m (in rebound, when compressionDamping is set)
  double compressionDamping = -1.0;  ///< c_comp, N s/m; < 0: linear damper, c both ways
  TimeFunctionPtr springTable;  ///< F_spring(L) in N versus length in m (a CubicSpline), optional
  TimeFunctionPtr damperTable;  ///< F_damper(Ldot) in N versus velocity in m/s, optional
  TimeFunctionPtr actuator;     ///< F_act(t) in N, optional
};

class SpringDamper final : public MarkerPairForce {
 public:
  SpringDamper(std::string name, MarkerRef markerI, MarkerRef markerJ,
               SpringDamperParameters parameters);
  std::string_view kind() const override { return "spring_damper"; }
  void initialize() override;
  /// A stiff spring of zero free length pulls its markers together: usually a forgotten key.
  std::string dataWarning() const override;
  void addForces(const KinematicsView& kin, double t, ForceAccumulator& acc) const override;
  /// 1/2 k (L - L0)^2 (table springs are not counted).
  double potentialEnergy(const KinematicsView& kin, double t) const override;
  /// Length, rate and tension at the current state.
  struct Values { double length, rate, tension; };
  Values values(const KinematicsView& kin, double t) const;
  int numChannels() const override { return 3; }
  std::string channelName(int k) const override { return k == 0 ? "length" : k == 1 ? "rate" : "tension"; }
  std::string channelUnit(int k) const override { return k == 0 ? "m" : k == 1 ? "m/s" : "N"; }
  double channelValue(const KinematicsView& kin, double t, int k) const override {
    const Values v = values(kin, t);
    return k == 0 ? v.length : k == 1 ? v.rate : v.tension;
  }

 private:
  SpringDamperParameters p_;
};

}  // namespace odyn
