#pragma once
// The powertrain-only path's load (powertrain.md B9): a lumped vehicle with road load and a
// longitudinal-slip tire on the driven wheels. States: vehicle speed v (m/s, inertia
// m + 2 J_w / r^2: the undriven wheels roll without slip), distance x (m), driven-wheel
// speed w (rad/s, inertia 2 J_w).
#include "odyn/powertrain/Driveline.h"

namespace odyn {

struct LumpedVehicleParameters {
  double mass = 1310.84;             ///< kg (Table 2)
  double dragCoefficient = 0.36;     ///< C_d
  double airDensity = 1.166;         ///< kg/m^3
  double frontalArea = 1.8;          ///< m^2
  double rollingResistance = 0.01144053;
  double gravity = 9.80665;          ///< m/s^2
  double grade = 0.0;                ///< rad, positive uphill
  double tireRadius = 0.286;         ///< m (Table 2)
  double wheelInertia = 0.91;        ///< kg m^2 per wheel (Table 1, I_yy)
  // Magic Formula, pure longitudinal slip (MathWorks dry tarmac; D = road mu).
  double B = 10.0, C = 1.9, D = 0.85, E = 0.97;
  double cgToRearAxle = 1.57;        ///< b, m (61 % front)
  double wheelbase = 2.57;           ///< L, m (Table 1)
  double cgHeight = 0.55;            ///< h, m
  double maxBrakeTorque = 2500.0;    ///< N m on the driven wheels at full brake
  /// Rigid tire (no slip): the wheel speed is tied to v/r by a constraint row instead.
  bool rigidTire = false;
  double initialSpeed = 0.0;         ///< m/s
};

class LumpedVehicle final : public PowertrainElement, public SpeedSource, public VehicleSpeedSignal {
 public:
  LumpedVehicle(std::string name, const LumpedVehicleParameters& p, std::string driver = "");
  std::string_view kind() const override { return "lumped_vehicle"; }
  void resolveReferences(const ElementDirectory& model) override;
  void initialize() override;
  int numStates() const override { return 8; }
  /// States 3..7: energy dissipated by drag, rolling resistance, tire slip, brakes, and the
  /// work done against the grade (J).
  bool isQuadrature(int k) const override { return k >= 3; }
  double quadratureRate(const PowertrainContext& ctx, int k) const override;
  std::string stateName(int k) const override;
  std::string stateUnit(int k) const override;
  double stateInertia(int k) const override;
  void initialStates(double* z0) const override;
  void computeRates(const PowertrainContext& ctx, RateAccumulator& f) const override;
  int numRows() const override { return p_.rigidTire ? 1 : 0; }
  void writeRows(const PowertrainContext& ctx, PowertrainRowWriter& w) const override;
  int speedIndex(const std::string& port) const override { return port == "vehicle" ? stateIndex(0) : stateIndex(2); }
  int numChannels() const override { return 6; }
  std::string channelName(int k) const override;
  std::string channelUnit(int k) const override;
  double channelValue(const PowertrainContext& ctx, int k) const override;

  /// Vehicle speed (m/s) and the forces at the current state.
  double speed(const PowertrainContext& ctx) const { return ctx.state(stateIndex(0)); }
  double forwardSpeed(const PowertrainContext& ctx) const override { return speed(ctx); }
  struct Forces { double Fx, slip, Fz, drag, rolling, grade, brake; };
  Forces forces(const PowertrainContext& ctx) const;
  const LumpedVehicleParameters& parameters() const { return p_; }

 private:
  LumpedVehicleParameters p_;
  std::string driverName_;
  const DriverCommand* driver_ = nullptr;
};

}  // namespace odyn
