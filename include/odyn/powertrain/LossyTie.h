#pragma once
// LossyTie: a one-row kinematic tie (gear, belt, final drive) that transmits its torque with
// efficiency eta in the direction of the power flow. The direction is a mode, switched by an
// event when the transmitted power lambda * w_in has reversed by more than a hysteresis of
// 2 W: without it, a tie carrying almost no power (coasting, the start from rest) switches
// back and forth, since the efficiency jumps with the mode (a Filippov sliding mode). Within
// the band the loss can be slightly negative (at most 2 W (1 - eta)); it is integrated, like
// every loss, as the element's quadrature state "loss", so energy balances still close.
#include "odyn/powertrain/PowertrainElement.h"

namespace odyn {

class LossyTie : public PowertrainElement {
 public:
  LossyTie(std::string name, double efficiency) : PowertrainElement(std::move(name)), eta_(efficiency) {}
  /// Reversed power (W) needed to switch the power-flow direction.
  static constexpr double kPowerHysteresis = 2.0;

  int numModes() const override { return 1; }
  int numSwitchingFunctions() const override { return 1; }
  double switchingFunction(const PowertrainContext& ctx, int) const override;
  std::string handleEvent(const PowertrainContext& ctx, int, std::vector<int>& modes) const override;

  int numStates() const override { return 1; }
  std::string stateName(int) const override { return "loss"; }
  std::string stateUnit(int) const override { return "J"; }
  bool isQuadrature(int) const override { return true; }
  double quadratureRate(const PowertrainContext& ctx, int) const override { return lossPower(ctx); }

  /// eta when power flows from the input to the output, 1/eta the other way.
  double efficiencyFactor(const PowertrainContext& ctx) const;
  /// Power lost in the tie, lambda w_in (1 - eta^s) (W).
  double lossPower(const PowertrainContext& ctx) const;

 protected:
  /// Global index of the input shaft's speed state (the row's first term).
  virtual int inputState() const = 0;
  double efficiency() const { return eta_; }
  /// Fails unless 0 < eta <= 1.
  void checkEfficiency() const;

 private:
  double eta_;
};

}  // namespace odyn
