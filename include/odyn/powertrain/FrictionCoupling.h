#pragma once
// FrictionCoupling: what every friction coupling between two speeds shares (the wet
// clutch, a torque converter's lock-up clutch): the heat it turns slip into, and its lock.
// Modes: 0 slipping with w_in > w_out, 1 locked, 2 slipping with w_in < w_out. Locked adds
// the row w_in - w_out = 0, whose multiplier is the transmitted torque. Events: 0, lock-up,
// the slip speed reaching zero; 1, break-away, the torque the lock needs exceeding the
// capacity. A kind gives the capacity, its torques while slipping and its channels.
#include <string>
#include <vector>

#include "odyn/powertrain/Capabilities.h"
#include "odyn/powertrain/PowertrainElement.h"

namespace odyn {

class FrictionCoupling : public PowertrainElement, public LockableCoupling {
 public:
  using PowertrainElement::PowertrainElement;
  static constexpr int kSlipForward = 0, kLocked = 1, kSlipBackward = 2;

  int numModes() const override { return 1; }
  int numStates() const override { return 1; }
  std::string stateName(int) const override { return "heat"; }
  std::string stateUnit(int) const override { return "J"; }
  bool isQuadrature(int) const override { return true; }
  int numRows() const override { return 1; }
  bool rowActive(const PowertrainContext& ctx, int) const override { return locked(ctx); }
  void writeRows(const PowertrainContext& ctx, PowertrainRowWriter& w) const override;
  int numSwitchingFunctions() const override { return 2; }
  double switchingFunction(const PowertrainContext& ctx, int k) const override;
  std::string handleEvent(const PowertrainContext& ctx, int k, std::vector<int>& modes) const override;
  /// A lock that needs more than the capacity slips in the direction of its torque.
  void validateModes(const PowertrainContext& ctx, std::vector<int>& modes) const override;
  bool locked(const PowertrainContext& ctx) const override { return ctx.mode(modeOffset()) == kLocked; }

  /// The torque the lock can hold (N m).
  virtual double lockCapacity(const PowertrainContext& ctx) const = 0;
  /// w_in - w_out (rad/s).
  double slip(const PowertrainContext& ctx) const { return ctx.state(in_) - ctx.state(out_); }

 protected:
  /// Whether a slipping coupling may lock now (false: it has no capacity to).
  virtual bool canLock(const PowertrainContext&) const { return true; }
  /// Called with the new modes when the coupling locks.
  virtual void onLock(std::vector<int>& /*modes*/) const {}
  int in_ = -1, out_ = -1;  ///< the input and output speed states
};

}  // namespace odyn
