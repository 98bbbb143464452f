// The Table 1 car's modes (issue 15) against hand estimates made from vehicle.md's data, not
// from the code under test:
//  - at rest on its tires: body bounce 1.39 Hz, pitch 4.80 Hz, front wheel hop 12.8 Hz
//    (vehicle.md section 6), and roll from a two-degree-of-freedom roll-lateral model;
//  - at 80 km/h with the steering held: the lateral/yaw eigenvalues of the linear bicycle model
//    built from vehicle.md's cornering stiffnesses, axle loads and masses.
// docs/linear.md explains every difference.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>

#include "odyn/integrators/Scenario.h"
#include "odyn/integrators/Simulator.h"
#include "odyn/io/ModelFile.h"
#include "odyn/linear/Linearize.h"
#include "odyn/linear/Modes.h"
#include "odyn/system/Channels.h"

using namespace odyn;

namespace {

std::string modelPath(const std::string& name) { return std::string(ODYN_SOURCE_DIR) + "/models/" + name; }

// The oscillatory (not neutral) modes whose largest share is `coordinate`.
std::vector<Mode> ledBy(const std::vector<Mode>& modes, const std::string& coordinate) {
  std::vector<Mode> out;
  for (const Mode& m : modes)
    if (m.oscillatory && !m.neutral && !m.participation.empty() && m.participation.front().first == coordinate) out.push_back(m);
  return out;
}

constexpr double kChassisMass = 1310.84, kTotalMass = 1430.64, kCgHeight = 0.530;

// Roll at rest: the body rolls on its springs and tires (roll stiffness 28.0 + 213.2 kN m/rad,
// vehicle.md section 6) while it moves sideways against the tires' lateral force, which at
// rest is a damper: alpha = atan(v_y / V_low), V_low = 1 m/s, so c = C_alpha / V_low per tire
// (48.0 and 34.8 kN/rad, section 4). The front tires act through the front roll centre
// (30 mm, section 2), the rear ones at the rigid axle's centre (0.3277 m), whose lateral
// velocity the tire reads. Roll inertia: the chassis' 331.06 kg m^2 and the rear wheels.
double rollEstimateHz() {
  const double I = 331.06 + 2 * 19.2 * (0.73 * 0.73 + 0.2023 * 0.2023) + 2 * 0.517;
  const double K = 28.0e3 + 213.2e3, cf = 2 * 48.0e3, cr = 2 * 34.8e3;
  const double af = kCgHeight - 0.030, ar = kCgHeight - 0.3277;
  Eigen::Matrix2d M, C, Kk;
  M << kTotalMass, 0, 0, I;
  C << cf + cr, cf * af + cr * ar, cf * af + cr * ar, cf * af * af + cr * ar * ar;
  Kk << 0, 0, 0, K;
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A.topRightCorner<2, 2>().setIdentity();
  A.bottomLeftCorner<2, 2>() = -M.inverse() * Kk;
  A.bottomRightCorner<2, 2>() = -M.inverse() * C;
  Eigen::EigenSolver<Eigen::Matrix4d> es(A);
  double f = 0;
  for (int k = 0; k < 4; ++k)
    if (es.eigenvalues()[k].imag() > 0) f = std::abs(es.eigenvalues()[k]) / (2 * M_PI);
  return f;
}

// Yaw inertia of the whole car about its centre of mass (x = -1.0023), from vehicle.md's
// bodies (sections 2, 3): chassis, front corners (LCA, UCA, spindle, wheel) and rear wheels.
double yawInertia() {
  const double xg = -1.0023;
  double I = 1638.7 + kChassisMass * std::pow(-1.0186 - xg, 2);
  const double front[4][4] = {{4.5, 0.5127, 0.110, 0}, {2.0, 0.4995, 0.0245, 0}, {15.0, 0.68, 0.05, 0}, {19.2, 0.73, 0.517, 0}};
  for (const auto& b : front) I += 2 * (b[2] + b[0] * (xg * xg + b[1] * b[1]));
  I += 2 * (0.517 + 19.2 * (std::pow(-2.57 - xg, 2) + 0.73 * 0.73));
  return I;
}

}  // namespace

TEST(VehicleModes, AtRestBounceAndPitchRollAndWheelHopMatchTheHandEstimates) {
  LoadedModel lm = loadModelFile(modelPath("vehicle14.yaml"));
  State s = lm.model->initialState();
  prepareStart(*lm.model, s, StartOptions{true, 0.0});
  const LinearModel lin = linearize(*lm.model, s, lm.inputs);
  EXPECT_EQ(lin.mechanismDof, 14);
  const std::vector<Mode> modes = modalAnalysis(lin);
  const auto bounce = ledBy(modes, "chassis z"), pitch = ledBy(modes, "chassis pitch"), roll = ledBy(modes, "chassis roll");
  ASSERT_EQ(bounce.size(), 1u);
  ASSERT_EQ(pitch.size(), 1u);
  ASSERT_GE(roll.size(), 1u);
  EXPECT_NEAR(bounce[0].naturalFrequencyHz / 1.39, 1.0, 0.10);
  EXPECT_NEAR(pitch[0].naturalFrequencyHz / 4.80, 1.0, 0.10);
  const double rollHand = rollEstimateHz();
  EXPECT_NEAR(roll[0].naturalFrequencyHz / rollHand, 1.0, 0.10);
  std::vector<Mode> hop = ledBy(modes, "fl_wheel z");
  for (const Mode& m : ledBy(modes, "fr_wheel z")) hop.push_back(m);
  ASSERT_EQ(hop.size(), 2u);  // in phase and in opposition
  for (const Mode& m : hop) EXPECT_NEAR(m.naturalFrequencyHz / 12.8, 1.0, 0.10);
  std::printf("at rest: bounce %.3f Hz (1.39), pitch %.3f Hz (4.80), roll %.3f Hz (hand %.3f), hop %.3f / %.3f Hz (12.8)\n",
              bounce[0].naturalFrequencyHz, pitch[0].naturalFrequencyHz, roll[0].naturalFrequencyHz, rollHand,
              hop[0].naturalFrequencyHz, hop[1].naturalFrequencyHz);
}

TEST(VehicleModes, At80KmHTheLateralYawEigenvaluesMatchTheBicycleModel) {
  LoadedModel lm = loadModelFile(modelPath("vehicle14_step_steer.yaml"));  // steering held by its drivers
  SimulatorOptions so;
  so.start = StartOptions{true, 80 / 3.6};
  Simulator sim(*lm.model, lm.inputs, so);
  sim.doStep(0.45);  // straight running: the steer step starts at 0.5 s
  const double u = sim.output("chassis.vx");
  const LinearModel lin = linearize(*lm.model, sim.state(), lm.inputs);
  EXPECT_EQ(lin.mechanismDof, 12);
  // The bicycle model in (v_y, r): axle loads 2 x 4280.5 N and 2 x 2736.7 N, wheelbase 2.57 m,
  // cornering stiffness 48.0 and 34.8 kN/rad per tire (vehicle.md sections 4 and 6).
  const double g = 9.80665, L = 2.57, Wf = 2 * 4280.5, Wr = 2 * 2736.7;
  const double m = (Wf + Wr) / g, a = L * Wr / (Wf + Wr), b = L - a, Cf = 2 * 48.0e3, Cr = 2 * 34.8e3, Iz = yawInertia();
  Eigen::Matrix2d A;
  A << -(Cf + Cr) / (m * u), -(a * Cf - b * Cr) / (m * u) - u, -(a * Cf - b * Cr) / (Iz * u), -(a * a * Cf + b * b * Cr) / (Iz * u);
  const Eigen::EigenSolver<Eigen::Matrix2d> es(A);
  std::complex<double> bicycle = es.eigenvalues()[0];
  if (bicycle.imag() < 0) bicycle = std::conj(bicycle);
  ASSERT_GT(bicycle.imag(), 0) << "the bicycle model's pair";
  const auto lateral = ledBy(modalAnalysis(lin), "chassis y");
  ASSERT_EQ(lateral.size(), 1u);
  const std::complex<double> odyn = lateral[0].eigenvalue;
  EXPECT_LT(std::abs(odyn - bicycle) / std::abs(bicycle), 0.10);
  std::printf("80 km/h (u = %.3f m/s): lateral/yaw %.3f %+.3fi 1/s, bicycle %.3f %+.3fi 1/s (Iz %.0f kg m^2)\n", u,
              odyn.real(), odyn.imag(), bicycle.real(), bicycle.imag(), Iz);
}

namespace {

// Local maxima (time, value) of y(t) after removing a least-squares cubic trend.
std::vector<std::pair<double, double>> detrendedPeaks(const std::vector<double>& t, const std::vector<double>& y) {
  const int n = static_cast<int>(t.size());
  Eigen::MatrixXd V(n, 4);
  Eigen::VectorXd b(n);
  for (int k = 0; k < n; ++k) {
    const double s = t[static_cast<std::size_t>(k)] - t.front();
    V.row(k) << 1, s, s * s, s * s * s;
    b[k] = y[static_cast<std::size_t>(k)];
  }
  const Eigen::VectorXd r = b - V * V.colPivHouseholderQr().solve(b);
  std::vector<std::pair<double, double>> peaks;
  for (int k = 1; k + 1 < n; ++k)
    if (r[k] > r[k - 1] && r[k] > r[k + 1]) peaks.emplace_back(t[static_cast<std::size_t>(k)], r[k]);
  return peaks;
}

}  // namespace

// The coupled car with compliant half-shafts (coupling a), just after the start clutch locks:
// the driveline's shuffle mode against a two-inertia hand estimate (engine, primary and
// secondary pulleys and differential reflected through the CVT ratio and final drive, each
// lossy tie passing eta of the torque; the car's mass and wheels on the other side of the
// half-shafts' 2 x 8 kN m/rad), and against the oscillation the launch itself shows after the
// lock (its period and logarithmic decrement).
// Records the launch: the clutch's lock, the state 0.05 s after it, the half-shaft torque.
struct LaunchRecorder final : OutputSink {
  explicit LaunchRecorder(const Model& m) : channels(m), mode(channels.find("clutch.mode")),
      torque(channels.find("half_shafts.wheel_torque")), cvtRatio(channels.find("cvt.ratio")) {}
  void output(const State& s, DynamicSystem& sys) override {
    channels.evaluate(s, sys, row);
    if (tLock < 0 && row[static_cast<std::size_t>(mode)] != 0) tLock = s.t;
    if (tLock < 0) return;
    t.push_back(s.t);
    y.push_back(row[static_cast<std::size_t>(torque)]);
    if (linearizeAt.q.size() == 0 && s.t >= tLock + 0.05 - 1e-9) linearizeAt = s, ratio = row[static_cast<std::size_t>(cvtRatio)];
  }
  ChannelSet channels;
  const int mode, torque, cvtRatio;
  std::vector<double> row, t, y;
  double tLock = -1, ratio = 0;
  State linearizeAt;
};

TEST(VehicleModes, TheDrivelineShuffleAfterTheClutchLocksMatchesTheLaunch) {
  LoadedModel lm = loadModelFile(modelPath("vehicle14_cvt_halfshafts.yaml"));
  State s = lm.model->initialState();
  prepareStart(*lm.model, s, StartOptions{true, 0.0});
  IntegratorOptions o;
  o.rtol = o.atol = 1e-6;  // the file's
  DynamicSystem sys(*lm.model, LinearAlgebra::Sparse);
  LaunchRecorder rec(*lm.model);
  const RunResult r = makeIntegrator("pece", o)->run(sys, s, 4.2, 0.002, &rec, {});
  ASSERT_TRUE(r.completed) << r.message;
  ASSERT_GT(rec.tLock, 0) << "the clutch did not lock";
  const double tLock = rec.tLock, ratio = rec.ratio;
  const LinearModel lin = linearize(*lm.model, rec.linearizeAt, lm.inputs);
  std::vector<double> t, torque;
  for (std::size_t k = 0; k < rec.t.size(); ++k)
    if (rec.t[k] <= tLock + 0.55) t.push_back(rec.t[k]), torque.push_back(rec.y[k]);
  const std::vector<Mode> shuffle = ledBy(modalAnalysis(lin), "engine.speed");
  ASSERT_EQ(shuffle.size(), 1u);
  const Mode& m = shuffle[0];
  // Hand estimate (cvt_transaxle.yaml, the file's final drive and half-shafts, vehicle.md).
  const double Je = 0.0984, Jp = 0.03, Js = 0.04, Jd = 0.05, iFd = 3.611, etaCvt = 0.90, etaFd = 0.97;
  const double J1 = etaFd * iFd * iFd * (Js + etaCvt * ratio * ratio * (Je + Jp)) + Jd;
  const double J2 = kTotalMass * 0.320 * 0.320 + 4 * 0.91, k = 2 * 8000.0;
  const double fHand = std::sqrt(k * (1 / J1 + 1 / J2)) / (2 * M_PI);
  EXPECT_NEAR(m.naturalFrequencyHz / fHand, 1.0, 0.05);
  // The launch: the half-shaft torque's oscillation after the lock.
  const auto peaks = detrendedPeaks(t, torque);
  ASSERT_GE(peaks.size(), 3u);
  const double period = (peaks[2].first - peaks[0].first) / 2;
  const double decrement = std::log(peaks[0].second / peaks[1].second) / (peaks[1].first - peaks[0].first) * period;
  const double zetaLaunch = decrement / std::sqrt(4 * M_PI * M_PI + decrement * decrement);
  EXPECT_NEAR(1 / period / m.dampedFrequencyHz, 1.0, 0.10);
  EXPECT_NEAR(zetaLaunch / m.dampingRatio, 1.0, 0.30);
  std::printf("shuffle at t = %.3f s (lock %.3f s, ratio %.3f): %.3f Hz, zeta %.3f; hand %.3f Hz; launch %.3f Hz "
              "(damped; linear %.3f), zeta %.3f\n",
              rec.linearizeAt.t, tLock, ratio, m.naturalFrequencyHz, m.dampingRatio, fHand, 1 / period, m.dampedFrequencyHz,
              zetaLaunch);
}
