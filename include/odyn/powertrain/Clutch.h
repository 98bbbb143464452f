#pragma once
// The clutch actuator (powertrain.md B4) and the wet multi-plate start clutch (B5), whose
// lock is a state-rate constraint row switched on and off by events.
#include "odyn/powertrain/Driveline.h"
#include "odyn/powertrain/FrictionCoupling.h"

namespace odyn {

struct ClutchActuatorParameters {
  double timeConstant = 0.2;    ///< tau_b, s (Table 2)
  double maxPressure = 8e5;     ///< Pa (Table 2)
  double engageStartRpm = 1000; ///< N_0
  double engageFullRpm = 3000;  ///< N_1
  /// The latch lets go when the engine, dragged down by a slowing car through the locked
  /// clutch, falls below this speed (rpm; 0: never).
  double unlatchRpm = 1000;
};

/// P' = (P_cmd - P) / tau, P_cmd = P_max sat01((N_e - N_0)/(N_1 - N_0)), latched to P_max
/// after the clutch locks, until the engine speed falls below unlatchRpm (an event): the
/// command then follows the engine speed again, so a car braking to a stop opens its clutch
/// and the engine returns to idle instead of stalling.
class ClutchActuator final : public PowertrainElement, public PressureSource {
 public:
  ClutchActuator(std::string name, ClutchActuatorParameters p, std::string engine, std::string clutch);
  std::string_view kind() const override { return "clutch_actuator"; }
  void resolveReferences(const ElementDirectory& model) override;
  void initialize() override;
  int numStates() const override { return 1; }
  std::string stateName(int) const override { return "pressure"; }
  std::string stateUnit(int) const override { return "Pa"; }
  int numModes() const override { return 1; }  // 1 once latched
  void computeRates(const PowertrainContext& ctx, RateAccumulator& f) const override;
  double pressure(const PowertrainContext& ctx) const override { return ctx.state(stateIndex(0)); }
  /// Latches full pressure: the clutch stays applied once it has locked.
  void onCouplingLocked(std::vector<int>& modes) const override;
  double command(const PowertrainContext& ctx) const;
  /// Latched: the engine speed above unlatchRpm (rpm), else 1.
  int numSwitchingFunctions() const override { return p_.unlatchRpm > 0 ? 1 : 0; }
  double switchingFunction(const PowertrainContext& ctx, int) const override;
  std::string handleEvent(const PowertrainContext& ctx, int, std::vector<int>& modes) const override;

 private:
  ClutchActuatorParameters p_;
  std::string engineName_, clutchName_;
  int engineSpeed_ = -1;  ///< the engine's speed state (its SpeedSource port)
  const LockableCoupling* clutch_ = nullptr;
};

struct WetClutchParameters {
  double friction = 0.073;       ///< mu (Table 2)
  int faces = 6;                 ///< friction interfaces (Table 2: 6 plates)
  double outerRadius = 0.0838;   ///< m
  double innerRadius = 0.06345;  ///< m
  /// Pressure source: the actuator element's name, or a fixed pressure (Pa) when empty.
  std::string actuator;
  double fixedPressure = 0.0;
};

/// Slipping, it transmits T_cap sign(slip); its lock, modes and events are those of every
/// FrictionCoupling (FrictionCoupling.h).
class WetClutch final : public FrictionCoupling {
 public:
  WetClutch(std::string name, WetClutchParameters p, std::string input, std::string output,
            std::string inputPort = "", std::string outputPort = "");
  std::string_view kind() const override { return "wet_clutch"; }
  void resolveReferences(const ElementDirectory& model) override;
  void initialize() override;
  double quadratureRate(const PowertrainContext& ctx, int) const override { return locked(ctx) ? 0.0 : torque(ctx) * slip(ctx); }
  void computeRates(const PowertrainContext& ctx, RateAccumulator& f) const override;
  int numChannels() const override { return 5; }
  std::string channelName(int k) const override;
  std::string channelUnit(int k) const override;
  double channelValue(const PowertrainContext& ctx, int k) const override;

  double capacity(const PowertrainContext& ctx) const;
  const PressureSource* pressureSource() const override { return actuator_; }
  double lockCapacity(const PowertrainContext& ctx) const override { return capacity(ctx); }
  /// Torque transmitted from input to output (the multiplier when locked).
  double torque(const PowertrainContext& ctx) const;
  /// Mean friction radius (uniform pressure) and piston area.
  double meanRadius() const;
  double area() const;

 private:
  WetClutchParameters p_;
  std::string inName_, outName_, inPort_, outPort_;
  const PressureSource* actuator_ = nullptr;
  void onLock(std::vector<int>& modes) const override;  // tells the pressure source
};

}  // namespace odyn
