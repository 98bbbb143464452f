#pragma once
// The engine (powertrain.md B3): crankshaft speed with inertia, torque build-up lag from a
// torque map over throttle and speed, and fuel flow from a BSFC map.
#include "odyn/math/Tables.h"
#include "odyn/powertrain/Driveline.h"

namespace odyn {

struct EngineParameters {
  double inertia = 0.0984;          ///< J_e, kg m^2 (Table 2)
  double torqueTimeConstant = 0.1;  ///< tau_T, s (Table 2)
  Table2D torqueMap;                ///< N m over (throttle 0..1, speed rpm)
  Table2D bsfcMap;                  ///< g/kWh over (speed rpm, BMEP bar)
  double displacement = 2.0e-3;     ///< m^3
  double fuelDensity = 730.0;       ///< g/L (Table 2)
  double initialSpeedRpm = 750.0;
  double fuelCutSpeedRpm = 1200.0;
  double idleFuelRate = 0.2;        ///< g/s at 750 rpm, no load, scaled with speed
};

/// The default map of powertrain.md section 5: T_fr + (T_WOT - T_fr) g(theta, N) with
/// g = 1 - (1 - min(theta / theta_s, 1))^2, theta_s = 0.25 + 0.55 N / 6500.
Table2D defaultTorqueMap();
/// ADVISOR FC_SI95 BSFC (g/kWh) over speed and BMEP (powertrain.md section 5).
Table2D defaultBsfcMap();

class Engine final : public PowertrainElement, public SpeedSource {
 public:
  Engine(std::string name, EngineParameters p, std::string throttle);
  std::string_view kind() const override { return "engine"; }
  void resolveReferences(const ElementDirectory& model) override;
  void initialize() override;
  int numStates() const override { return 4; }
  bool isQuadrature(int k) const override { return k == 3; }
  double quadratureRate(const PowertrainContext& ctx, int) const override { return torque(ctx) * speed(ctx); }
  std::string stateName(int k) const override;
  std::string stateUnit(int k) const override;
  double stateInertia(int k) const override { return k == 0 ? p_.inertia : 0.0; }
  void initialStates(double* z0) const override;
  void computeRates(const PowertrainContext& ctx, RateAccumulator& f) const override;
  int speedIndex(const std::string&) const override { return stateIndex(0); }
  int numChannels() const override { return 3; }
  std::string channelName(int k) const override;
  std::string channelUnit(int k) const override;
  double channelValue(const PowertrainContext& ctx, int k) const override;

  double speed(const PowertrainContext& ctx) const { return ctx.state(stateIndex(0)); }
  double speedRpm(const PowertrainContext& ctx) const;
  double torque(const PowertrainContext& ctx) const { return ctx.state(stateIndex(1)); }
  double fuelRate(const PowertrainContext& ctx) const;  ///< g/s

 private:
  EngineParameters p_;
  std::string throttleName_;
  const ThrottleSignal* throttle_ = nullptr;
};

}  // namespace odyn
