#pragma once
// TorqueConverter: a hydrodynamic torque converter between an input (pump, impeller) and an
// output (turbine) speed, with a lock-up clutch in parallel (docs/powertrain.md, "Torque
// converter"). The hydrodynamic part follows the capacity-factor description used with
// Kotwicki's (1982) converter data: with the speed ratio SR = w_t / w_p in [0, 1],
//   T_p = (N_p / K(SR))^2,  T_t = TR(SR) T_p,   N_p in rpm, K in rpm / sqrt(N m),
// T_p the torque the pump absorbs from the input, T_t the torque the turbine delivers. Beyond
// the tables' last speed ratio SR_c (< 1) the torque falls linearly to zero at SR = 1, so it
// is continuous through the coupling point. When the turbine is the faster member (coasting)
// the flow reverses: the turbine drives with SR' = w_p / w_t, as a coupling (TR = 1).
// The lock-up clutch has the capacity C(t) >= 0 (N m, the command); it slips with C sign(slip)
// and locks like the wet clutch (the slip crossing zero; break-away when the torque the lock
// needs exceeds C). One quadrature state: the heat of the fluid and of the lock-up clutch.
#include <string>

#include "odyn/math/Tables.h"
#include "odyn/math/TimeFunction.h"
#include "odyn/powertrain/FrictionCoupling.h"
#include "odyn/powertrain/PowertrainElement.h"

namespace odyn {

struct TorqueConverterParameters {
  LinearTable capacityFactor;  ///< K(SR), rpm / sqrt(N m)
  LinearTable torqueRatio;     ///< TR(SR)
  TimeFunctionPtr lockup;      ///< lock-up capacity C(t), N m (null: no lock-up clutch)
};

/// Illustrative tables of a passenger-car converter (stall torque ratio 2.1, coupling point
/// SR 0.87): replace them with the data of the converter modelled.
TorqueConverterParameters defaultTorqueConverter();

class TorqueConverter final : public FrictionCoupling {
 public:
  TorqueConverter(std::string name, TorqueConverterParameters p, std::string input, std::string output,
                  std::string inputPort = "", std::string outputPort = "");
  std::string_view kind() const override { return "torque_converter"; }
  void resolveReferences(const ElementDirectory& model) override;
  void initialize() override;
  double quadratureRate(const PowertrainContext& ctx, int) const override;
  void computeRates(const PowertrainContext& ctx, RateAccumulator& f) const override;
  int numSwitchingFunctions() const override { return p_.lockup ? 2 : 0; }
  int numChannels() const override { return 5; }
  std::string channelName(int k) const override;
  std::string channelUnit(int k) const override;
  double channelValue(const PowertrainContext& ctx, int k) const override;

  /// The hydrodynamic torques on the input and on the output shaft (N m) at (w_p, w_t).
  struct Torques {
    double input = 0.0, output = 0.0;
  };
  Torques hydrodynamic(double pumpSpeed, double turbineSpeed) const;
  /// The lock-up clutch's torque from input to output (the multiplier when locked).
  double lockupTorque(const PowertrainContext& ctx) const;
  double lockupCapacity(const PowertrainContext& ctx) const;
  double lockCapacity(const PowertrainContext& ctx) const override { return lockupCapacity(ctx); }
  double speedRatio(const PowertrainContext& ctx) const;


 private:
  // Torque magnitude through the fluid with the driving member at w (rad/s) and SR in [0, 1].
  double fluidTorque(double w, double sr) const;

  TorqueConverterParameters p_;
  std::string inName_, outName_, inPort_, outPort_;
  bool canLock(const PowertrainContext& ctx) const override { return lockupCapacity(ctx) > 0; }
};

}  // namespace odyn
