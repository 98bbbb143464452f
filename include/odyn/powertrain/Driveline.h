#pragma once
// Generic driveline elements: a shaft inertia, a torque source, a fixed-ratio gear tie with
// efficiency, and a final drive with open differential (straight-line: both driven wheels
// at one speed).
#include "odyn/math/TimeFunction.h"
#include "odyn/powertrain/Capabilities.h"
#include "odyn/powertrain/LossyTie.h"
#include "odyn/powertrain/PowertrainElement.h"

namespace odyn {

/// The speed state of `element` at `port` (a SpeedSource), or a ModelError naming `referrer`
/// that calls the missing element `what` ("refers to engine 'x', which does not exist").
int resolveSpeedState(const ElementDirectory& model, const PowertrainElement& referrer, const std::string& element,
                      const std::string& port, const char* what = "shaft");

/// A rigid shaft: one speed state (rad/s) with inertia J (kg m^2) and viscous loss c (N m s).
class Shaft final : public PowertrainElement, public SpeedSource {
 public:
  Shaft(std::string name, double inertia, double viscousLoss = 0.0, double initialSpeed = 0.0);
  std::string_view kind() const override { return "shaft"; }
  int numStates() const override { return 2; }
  std::string stateName(int k) const override { return k == 0 ? "speed" : "loss"; }
  std::string stateUnit(int k) const override { return k == 0 ? "rad/s" : "J"; }
  double stateInertia(int k) const override { return k == 0 ? J_ : 0.0; }
  void initialStates(double* z0) const override { z0[0] = w0_; z0[1] = 0.0; }
  bool isQuadrature(int k) const override { return k == 1; }
  double quadratureRate(const PowertrainContext& ctx, int) const override {
    const double w = ctx.state(stateIndex(0));
    return c_ * w * w;
  }
  void initialize() override;
  void computeRates(const PowertrainContext& ctx, RateAccumulator& f) const override;
  int speedIndex(const std::string&) const override { return stateIndex(0); }

 private:
  double J_, c_, w0_;
};

/// A torque T(t) (N m) applied to another element's shaft.
class TorqueSource final : public PowertrainElement {
 public:
  TorqueSource(std::string name, std::string shaft, TimeFunctionPtr torque);
  std::string_view kind() const override { return "torque_source"; }
  int numStates() const override { return 1; }
  std::string stateName(int) const override { return "work"; }
  std::string stateUnit(int) const override { return "J"; }
  bool isQuadrature(int) const override { return true; }
  double quadratureRate(const PowertrainContext& ctx, int) const override { return T_->value(ctx.t) * ctx.state(index_); }
  void resolveReferences(const ElementDirectory& model) override;
  void initialize() override;
  void computeRates(const PowertrainContext& ctx, RateAccumulator& f) const override;
  int numChannels() const override { return 1; }
  std::string channelName(int) const override { return "torque"; }
  std::string channelUnit(int) const override { return "N m"; }
  double channelValue(const PowertrainContext& ctx, int) const override { return T_->value(ctx.t); }

 private:
  std::string shaftName_;
  TimeFunctionPtr T_;
  int index_ = -1;
};

/// A rigid gear tie w_in - ratio w_out = 0 between two shafts; the output receives
/// eta * ratio times the tie torque when power flows from input to output (1/eta otherwise,
/// the flow direction being a mode switched by an event on the transmitted power).
class GearTie final : public LossyTie {
 public:
  GearTie(std::string name, std::string input, std::string output, double ratio, double efficiency = 1.0);
  std::string_view kind() const override { return "gear"; }
  void resolveReferences(const ElementDirectory& model) override;
  void initialize() override;
  int numRows() const override { return 1; }
  void writeRows(const PowertrainContext& ctx, PowertrainRowWriter& w) const override;
  int numChannels() const override { return 1; }
  std::string channelName(int) const override { return "torque"; }
  std::string channelUnit(int) const override { return "N m"; }
  double channelValue(const PowertrainContext& ctx, int) const override { return ctx.multiplier(rowIndex(0)); }

 protected:
  int inputState() const override { return in_; }

 private:
  std::string inName_, outName_;
  double ratio_;
  int in_ = -1, out_ = -1;
};

}  // namespace odyn
