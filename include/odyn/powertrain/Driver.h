#pragma once
// The driver (powertrain.md B1) and the throttle actuator (B2).
#include <memory>

#include "odyn/math/Tables.h"
#include "odyn/math/TimeFunction.h"
#include "odyn/powertrain/Capabilities.h"
#include "odyn/powertrain/PowertrainElement.h"

namespace odyn {


/// Scripted pedal and brake versus time, or speed following with a PI controller
/// (alpha = sat01(Kp e + Ki xi), xi' = e with conditional integration as anti-windup).
struct DriverParameters {
  TimeFunctionPtr pedal;         ///< scripted accelerator 0..1 versus time (null: speed following)
  TimeFunctionPtr brake;         ///< scripted brake 0..1 versus time (null: none)
  TimeFunctionPtr speedTarget;   ///< m/s versus time, for speed following
  double kp = 0.15;              ///< s/m
  double ki = 0.03;              ///< 1/m
  /// Whose speed is followed: a lumped_vehicle element, or a marker "body.marker" on a
  /// multibody vehicle (its velocity along the marker's x axis on the road plane).
  std::string vehicle;
};

class Driver final : public PowertrainElement, public DriverCommand {
 public:
  Driver(std::string name, DriverParameters p);
  std::string_view kind() const override { return "driver"; }
  void resolveReferences(const ElementDirectory& model) override;
  void initialize() override;
  int numStates() const override { return followsSpeed() ? 1 : 0; }
  std::string stateName(int) const override { return "speed_error_integral"; }
  std::string stateUnit(int) const override { return "m"; }
  void computeRates(const PowertrainContext& ctx, RateAccumulator& f) const override;
  std::vector<const Body*> bodiesRead() const override;
  /// pedal, brake; when following a speed also its target and the speed followed.
  int numChannels() const override { return followsSpeed() ? 4 : 2; }
  std::string channelName(int k) const override;
  std::string channelUnit(int k) const override { return k < 2 ? "-" : "m/s"; }
  double channelValue(const PowertrainContext& ctx, int k) const override;

  double pedal(const PowertrainContext& ctx) const override;
  double brake(const PowertrainContext& ctx) const override;
  bool followsSpeed() const { return !p_.pedal; }

 private:
  double rawPi(const PowertrainContext& ctx) const;
  double vehicleSpeed(const PowertrainContext& ctx) const;
  DriverParameters p_;
  const VehicleSpeedSignal* vehicle_ = nullptr;
  const Marker* marker_ = nullptr;
};

/// theta' = (alpha - theta) / tau; effective opening with an idle governor:
/// max(theta, sat[0, maxOpening](base + gain (N_idle - N_e))), N in rpm.
struct ThrottleParameters {
  double timeConstant = 0.15;   ///< tau_th, s (Table 2)
  double idleSpeedRpm = 750.0;
  double idleBase = 0.015;
  double idleGainPerRpm = 0.002;
  double idleMaxOpening = 0.1;
};

class ThrottleActuator final : public PowertrainElement, public ThrottleSignal {
 public:
  ThrottleActuator(std::string name, ThrottleParameters p, std::string driver, std::string engine);
  std::string_view kind() const override { return "throttle"; }
  void resolveReferences(const ElementDirectory& model) override;
  void initialize() override;
  int numStates() const override { return 1; }
  std::string stateName(int) const override { return "opening"; }
  std::string stateUnit(int) const override { return "-"; }
  void computeRates(const PowertrainContext& ctx, RateAccumulator& f) const override;
  int numChannels() const override { return 1; }
  std::string channelName(int) const override { return "effective_opening"; }
  std::string channelUnit(int) const override { return "-"; }
  double channelValue(const PowertrainContext& ctx, int) const override { return opening(ctx); }
  double opening(const PowertrainContext& ctx) const override;

 private:
  ThrottleParameters p_;
  std::string driverName_, engineName_;
  const DriverCommand* driver_ = nullptr;
  int engineSpeed_ = -1;  ///< the engine's speed state (its SpeedSource port)
};

}  // namespace odyn
