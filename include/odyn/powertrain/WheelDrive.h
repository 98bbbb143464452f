#pragma once
// The two ways the powertrain drives the multibody wheels (powertrain.md section 4).
//
// WheelFinalDrive, coupling (b): the monolithic coupling of the paper's eq. 9 (powertrain.md section 4, coupling b): a final
// drive with open differential whose output is the driven wheels' spin, a body velocity:
//   w_s - (i_f / 2) (phi'_L + phi'_R) = 0,   phi' = h . (omega_wheel - omega_carrier),
// h the wheel's spin axis (its hub marker's z axis). The multiplier is the final-drive input
// torque; each wheel receives eta^s i_f / 2 of it about h and the reaction body (the chassis
// for inboard half-shafts, by default the carrier) the opposite of i_f / 2 of it. The
// driveline inertia behind the differential is then carried exactly.
//
// HalfShafts, coupling (a): force coupling. The powertrain's differential output shaft and
// the wheels are joined by compliant half-shafts, whose torques are applied loads on the
// wheels (reaction on the reaction body) and whose twist reads the wheels' spin.
#include "odyn/multibody/Marker.h"
#include "odyn/powertrain/Driveline.h"

namespace odyn {

struct DrivenWheel {
  MarkerRef hub;          ///< on the wheel; z axis = spin axis
  MarkerRef carrier;      ///< on the body the wheel spins relative to (spindle, or chassis)
  std::string reaction;   ///< body taking the drive reaction ("" = the carrier's body)
};

class WheelFinalDrive final : public LossyTie {
 public:
  static constexpr double kDefaultRatio = 3.611, kDefaultEfficiency = 0.97;  ///< the final drive's (Table 2)
  WheelFinalDrive(std::string name, std::string input, std::string inputPort, DrivenWheel left, DrivenWheel right,
                  double ratio = kDefaultRatio, double efficiency = kDefaultEfficiency);
  std::string_view kind() const override { return "wheel_final_drive"; }
  void resolveReferences(const ElementDirectory& model) override;
  void initialize() override;
  bool couplesBodies() const override { return true; }
  std::vector<const Body*> bodiesRead() const override;
  int numRows() const override { return 1; }
  void writeRows(const PowertrainContext& ctx, PowertrainRowWriter& w) const override;
  int numChannels() const override { return 2; }
  std::string channelName(int k) const override { return k == 0 ? "input_torque" : "mean_wheel_spin"; }
  std::string channelUnit(int k) const override { return k == 0 ? "N m" : "rad/s"; }
  double channelValue(const PowertrainContext& ctx, int k) const override;
  /// phi' of wheel k (0 left, 1 right) at the context's body kinematics.
  double wheelSpin(const PowertrainContext& ctx, int k) const;

 protected:
  int inputState() const override { return in_; }

 private:
  std::string inName_, inPort_;
  DrivenWheel w_[2];
  double ratio_;
  int in_ = -1;
  const Marker* hub_[2] = {nullptr, nullptr};
  const Marker* carrier_[2] = {nullptr, nullptr};
  const Body* reaction_[2] = {nullptr, nullptr};
};

/// Spin of the hub marker's body about its z axis relative to the carrier's body (rad/s).
double relativeSpin(const PowertrainContext& ctx, const Marker& hub, const Marker& carrier);

/// Two compliant half-shafts behind an open differential: each wheel receives
///   T = k theta + c (w_d - phi'_mean),  theta' = w_d - phi'_mean,
/// with w_d the differential output shaft's speed and theta the mean twist (the open
/// differential splits the torque equally, so the two twists are equal). 2T loads w_d.
/// T acts on each wheel about its spin axis, -T on its reaction body.
class HalfShafts final : public PowertrainElement {
 public:
  static constexpr double kDefaultStiffness = 8000.0, kDefaultDamping = 20.0;  ///< N m/rad, N m s/rad
  HalfShafts(std::string name, std::string input, std::string inputPort, DrivenWheel left, DrivenWheel right,
             double stiffness, double damping);
  std::string_view kind() const override { return "half_shafts"; }
  void resolveReferences(const ElementDirectory& model) override;
  void initialize() override;
  int numStates() const override { return 2; }
  std::string stateName(int k) const override { return k == 0 ? "twist" : "loss"; }
  std::string stateUnit(int k) const override { return k == 0 ? "rad" : "J"; }
  bool isQuadrature(int k) const override { return k == 1; }
  double quadratureRate(const PowertrainContext& ctx, int) const override;
  void computeRates(const PowertrainContext& ctx, RateAccumulator& f) const override;
  bool loadsBodies() const override { return true; }
  void addBodyLoads(const PowertrainContext& ctx, ForceAccumulator& acc) const override;
  std::vector<const Body*> bodiesRead() const override;
  double potentialEnergy(const PowertrainContext& ctx) const override;
  int numChannels() const override { return 2; }
  std::string channelName(int k) const override { return k == 0 ? "wheel_torque" : "mean_wheel_spin"; }
  std::string channelUnit(int k) const override { return k == 0 ? "N m" : "rad/s"; }
  double channelValue(const PowertrainContext& ctx, int k) const override;
  /// Torque on each wheel (N m).
  double wheelTorque(const PowertrainContext& ctx) const;

 private:
  double slip(const PowertrainContext& ctx) const;  // w_d - phi'_mean
  std::string inName_, inPort_;
  DrivenWheel w_[2];
  double k_, c_;
  int in_ = -1;
  const Marker* hub_[2] = {nullptr, nullptr};
  const Marker* carrier_[2] = {nullptr, nullptr};
  const Body* reaction_[2] = {nullptr, nullptr};
};

}  // namespace odyn
