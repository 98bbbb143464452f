#pragma once
// The CVT ratio controller (powertrain.md B6), the variator (B7) and the final drive with
// open differential (B8).
#include "odyn/math/Tables.h"
#include "odyn/powertrain/Driveline.h"
#include "odyn/powertrain/Capabilities.h"

namespace odyn {

class Variator;

struct RatioControllerParameters {
  double minRatio = 0.442, maxRatio = 2.455;  ///< Table 2
  LinearTable targetSpeedRpm;                 ///< engine-speed target line versus pedal 0..1
  double minSecondarySpeed = 10.0;            ///< rad/s, below it hold the low ratio
};
RatioControllerParameters defaultRatioController();

/// i_d = sat(w_target(alpha) / w_s) once the clutch is locked and w_s is above a threshold,
/// i_max otherwise.
class RatioController final : public PowertrainElement {
 public:
  RatioController(std::string name, RatioControllerParameters p, std::string driver, std::string clutch,
                  std::string variator);
  std::string_view kind() const override { return "ratio_controller"; }
  void resolveReferences(const ElementDirectory& model) override;
  void initialize() override;
  int numChannels() const override { return 1; }
  std::string channelName(int) const override { return "target_ratio"; }
  std::string channelUnit(int) const override { return "-"; }
  double channelValue(const PowertrainContext& ctx, int) const override { return target(ctx); }
  double target(const PowertrainContext& ctx) const;
  const RatioControllerParameters& parameters() const { return p_; }

 private:
  RatioControllerParameters p_;
  std::string driverName_, clutchName_, variatorName_;
  const DriverCommand* driver_ = nullptr;
  const LockableCoupling* clutch_ = nullptr;  ///< a wet clutch or a torque converter's lock-up
  const Variator* variator_ = nullptr;
};

struct VariatorParameters {
  double primaryInertia = 0.03;    ///< J_p, kg m^2 [A]
  double secondaryInertia = 0.04;  ///< J_s, kg m^2 [A]
  double timeConstant = 0.8;       ///< tau_i, s (Table 2)
  double maxRatioRate = 1.0;       ///< 1/s
  double efficiency = 0.90;        ///< eta_cvt [A]
  double minRatio = 0.442, maxRatio = 2.455;
  double initialRatio = 2.455;
  /// Ratio target: the controller's name, or a fixed target when empty.
  std::string controller;
  double fixedTarget = 2.455;
};

/// States: primary speed w_p (J_p), secondary speed w_s (J_s), ratio i = w_p / w_s.
/// Row (belt): w_p - i w_s = 0 with Psi = [1, -i], R = [1, -eta^s i], gamma = i' w_s (the
/// rheonomic term of a changing ratio). Mode: power-flow direction s, switched by an event on
/// the belt power lambda w_p.
class Variator final : public LossyTie, public SpeedSource {
 public:
  Variator(std::string name, VariatorParameters p);
  std::string_view kind() const override { return "cvt_variator"; }
  void resolveReferences(const ElementDirectory& model) override;
  void initialize() override;
  int numStates() const override { return 4; }
  std::string stateName(int k) const override;
  std::string stateUnit(int k) const override;
  double stateInertia(int k) const override;
  void initialStates(double* z0) const override;
  bool isQuadrature(int k) const override { return k == 3; }
  void computeRates(const PowertrainContext& ctx, RateAccumulator& f) const override;
  int numRows() const override { return 1; }
  void writeRows(const PowertrainContext& ctx, PowertrainRowWriter& w) const override;
  int speedIndex(const std::string& port) const override { return port == "secondary" ? stateIndex(1) : stateIndex(0); }
  int numChannels() const override { return 3; }
  std::string channelName(int k) const override;
  std::string channelUnit(int k) const override;
  double channelValue(const PowertrainContext& ctx, int k) const override;

  double ratio(const PowertrainContext& ctx) const { return ctx.state(stateIndex(2)); }
  double ratioRate(const PowertrainContext& ctx) const;
  double secondarySpeed(const PowertrainContext& ctx) const { return ctx.state(stateIndex(1)); }

 protected:
  int inputState() const override { return stateIndex(0); }

 private:
  VariatorParameters p_;
  const RatioController* controller_ = nullptr;
};

/// Final drive with open differential, straight line: w_s - i_f w_wheel = 0, the wheel side
/// receiving eta_fd^s i_f times the torque. The wheel speed is another element's state
/// (the lumped vehicle's driven wheels).
class FinalDrive final : public LossyTie {
 public:
  static constexpr double kDefaultRatio = 3.611, kDefaultEfficiency = 0.97;  ///< Table 2
  FinalDrive(std::string name, std::string input, std::string inputPort, std::string wheels,
             double ratio = kDefaultRatio, double efficiency = kDefaultEfficiency);
  std::string_view kind() const override { return "final_drive"; }
  void resolveReferences(const ElementDirectory& model) override;
  void initialize() override;
  int numRows() const override { return 1; }
  void writeRows(const PowertrainContext& ctx, PowertrainRowWriter& w) const override;
  int numChannels() const override { return 2; }
  std::string channelName(int k) const override { return k == 0 ? "input_torque" : "wheel_torque"; }
  std::string channelUnit(int) const override { return "N m"; }
  double channelValue(const PowertrainContext& ctx, int k) const override;
  double ratio() const { return ratio_; }

 protected:
  int inputState() const override { return in_; }

 private:
  std::string inName_, inPort_, wheelName_;
  double ratio_;
  int in_ = -1, wheel_ = -1;
};

}  // namespace odyn
