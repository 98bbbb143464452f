// Maneuvers of the Table 1 car against independent predictions (issue 5):
//  - step steer at 80 km/h against the linear bicycle model built from vehicle.md's cornering
//    stiffnesses and axle loads (section 4 and 6), not from the code under test;
//  - a single bump at 50 km/h: bounded responses and the front wheel hop near 12.8 Hz.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "odyn/integrators/IdaIntegrator.h"
#include "odyn/integrators/PeceIntegrator.h"
#include "odyn/io/ModelFile.h"
#include "odyn/system/StaticEquilibrium.h"
#include "odyn/system/RollingStart.h"

using namespace odyn;

namespace {

// Records force-element channels ("element.channel") at every output, with the body
// accelerations of eq. 9 available to sensors.
struct ChannelRecorder final : OutputSink {
  std::vector<std::string> wanted;
  std::vector<double> t;
  std::map<std::string, std::vector<double>> values;
  void output(const State& s, DynamicSystem& sys) override {
    Vec vdot, lam, zdot, lamPt;
    sys.setModes(s.modes);
    sys.rates(s.t, s.q, s.v, s.z, vdot, lam, zdot, lamPt);
    KinematicsView kin(sys.workspace().kin, sys.workspace().modes);
    kin.setAccelerations(&vdot);
    t.push_back(s.t);
    for (const auto& w : wanted) {
      const auto dot = w.find('.');
      bool found = false;
      auto read = [&](const auto& element) {
        if (element.name() != w.substr(0, dot)) return;
        for (int k = 0; k < element.numChannels(); ++k)
          if (element.channelName(k) == w.substr(dot + 1)) {
            values[w].push_back(element.channelValue(kin, s.t, k));
            found = true;
          }
      };
      for (const auto& f : sys.model().forces()) read(*f);
      for (const auto& sensor : sys.model().sensors()) read(*sensor);
      if (!found) ADD_FAILURE() << "no channel " << w;
    }
  }
  double at(const std::string& ch, double time) const {
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] >= time - 1e-9) return values.at(ch)[k];
    return values.at(ch).back();
  }
};

// The model's initial state after the static settle (what `simulation: settle` does).
State settledState(const Model& m) {
  State s = m.initialState();
  Workspace ws(m);
  StaticOptions so;
  so.allowNeutralDirections = true;
  solveStaticEquilibrium(m, s, ws, so);
  return s;
}

std::unique_ptr<Integrator> integratorFor(bool ida, double tolerance) {
  IntegratorOptions o;
  o.rtol = o.atol = tolerance;
  if (ida) return std::make_unique<IdaIntegrator>(o);
  return std::make_unique<PeceIntegrator>(o);
}

// Loads a model file, settles it, starts it rolling and runs it.
RunResult runManeuver(const std::string& file, double speed, double tEnd, double dt, ChannelRecorder& rec, bool ida) {
  LoadedModel lm = loadModelFile(std::string(ODYN_SOURCE_DIR) + "/models/" + file);
  const Model& m = *lm.model;
  State s = settledState(m);
  Workspace ws(m);
  rollingStart(m, s, ws, Vec3(speed, 0, 0));
  DynamicSystem sys(m, LinearAlgebra::Sparse);
  return integratorFor(ida, 1e-7)->run(sys, s, tEnd, dt, &rec, {});
}

}  // namespace

class StepSteer : public ::testing::TestWithParam<bool> {};

TEST_P(StepSteer, SteadyStateMatchesTheLinearBicycleModel) {
  ChannelRecorder rec;
  rec.wanted = {"vehicle.speed", "vehicle.yaw_rate", "vehicle.ay", "vehicle.roll", "tire_fl.Fz", "tire_rl.Fz"};
  const RunResult r = runManeuver("vehicle14_step_steer.yaml", 80 / 3.6, 3.0, 0.01, rec, GetParam());
  ASSERT_TRUE(r.completed) << r.message;
  // Bicycle model: axle loads 2 x 4280.5 N and 2 x 2736.7 N, cornering stiffness per tire
  // 48.0 and 34.8 kN/rad (vehicle.md sections 4 and 6), wheelbase 2.57 m.
  const double g = 9.80665, L = 2.57;
  const double mf = 2 * 4280.5 / g, mr = 2 * 2736.7 / g, Cf = 2 * 48.0e3, Cr = 2 * 34.8e3;
  const double K = mf / Cf - mr / Cr;                       // rad per m/s^2
  const double delta = 0.8 * M_PI / 180 * 0.99027;          // road wheel: steer about k, tilted 8 deg
  const double v = rec.at("vehicle.speed", 3.0);
  const double rBicycle = v * delta / (L + K * v * v), ayBicycle = v * rBicycle;
  const double r3 = rec.at("vehicle.yaw_rate", 3.0), ay3 = rec.at("vehicle.ay", 3.0);
  // Steady: the yaw rate no longer changes over the last half second.
  EXPECT_LT(std::abs(r3 - rec.at("vehicle.yaw_rate", 2.5)), 2e-3 * r3);
  EXPECT_LT(ay3, 0.3 * g);  // the linear range
  EXPECT_NEAR(r3 / rBicycle, 1.0, 0.10);
  EXPECT_NEAR(ay3 / ayBicycle, 1.0, 0.10);
  // Understeer gradient of the multibody car, delta - L r / v = K_us a_y (deg/g): vehicle.md
  // predicts 0.61 deg/g for the tires alone and about 0.45 deg/g with load transfer.
  const double Kus = (delta - L * r3 / v) / ay3 * g * 180 / M_PI;
  EXPECT_GT(Kus, 0.2);
  EXPECT_LT(Kus, 0.9);
  // A left turn: the body rolls to the right (ISO roll positive), the left wheels unload.
  EXPECT_GT(rec.at("vehicle.roll", 3.0), 0.0);
  EXPECT_LT(rec.at("tire_fl.Fz", 3.0), rec.at("tire_fl.Fz", 0.4));
  RecordProperty("yaw_rate", std::to_string(r3) + " vs bicycle " + std::to_string(rBicycle));
  RecordProperty("ay", std::to_string(ay3) + " vs bicycle " + std::to_string(ayBicycle));
  RecordProperty("understeer_deg_per_g", std::to_string(Kus));
  std::printf("step steer (%s): yaw rate %.5f rad/s (bicycle %.5f, %+.1f %%), ay %.4f m/s^2 (bicycle %.4f, %+.1f %%), "
              "understeer %.3f deg/g, roll gradient %.2f deg/g\n",
              GetParam() ? "ida" : "pece", r3, rBicycle, 100 * (r3 / rBicycle - 1), ay3, ayBicycle,
              100 * (ay3 / ayBicycle - 1), Kus, rec.at("vehicle.roll", 3.0) * 180 / M_PI / (ay3 / g));
}

INSTANTIATE_TEST_SUITE_P(Both, StepSteer, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& i) { return std::string(i.param ? "ida" : "pece"); });

TEST(Bump, ResponsesStayBoundedAndTheFrontWheelHopsNearItsPredictedFrequency) {
  ChannelRecorder rec;
  rec.wanted = {"tire_fl.deflection", "tire_fl.Fz", "vehicle.z", "vehicle.pitch"};
  const RunResult r = runManeuver("vehicle14_bump.yaml", 50 / 3.6, 1.5, 0.001, rec, false);
  ASSERT_TRUE(r.completed) << r.message;
  const auto& d = rec.values["tire_fl.deflection"];
  const auto& z = rec.values["vehicle.z"];
  const auto& pitch = rec.values["vehicle.pitch"];
  double zmax = 0, pmax = 0;
  for (std::size_t k = 0; k < z.size(); ++k) {
    ASSERT_TRUE(std::isfinite(z[k]) && std::isfinite(d[k]));
    zmax = std::max(zmax, std::abs(z[k] - z[0]));
    pmax = std::max(pmax, std::abs(pitch[k]));
  }
  EXPECT_LT(zmax, 0.02);  // 30 mm bump: the body moves less than the road
  EXPECT_LT(pmax, 1.0);   // deg
  // Back to rest on the flat after the bump, at the static deflection.
  EXPECT_NEAR(d.back(), d.front(), 1e-3);
  // Hop: extrema of the front tire deflection once the wheel is back on the road after the
  // bump (it leaves it briefly), up to the rear wheels' arrival at 0.40 s.
  const double tFrontOff = (3.0 + 0.5) / (50 / 3.6);
  std::vector<double> ext;
  for (std::size_t k = 1; k + 1 < d.size(); ++k) {
    const double t = rec.t[k];
    if (t < tFrontOff + 0.02 || t > 0.40) continue;
    if (rec.values["tire_fl.Fz"][k] <= 0) continue;
    if ((d[k] - d[k - 1]) * (d[k + 1] - d[k]) < 0) ext.push_back(t);
  }
  ASSERT_GE(ext.size(), 3u);
  const double f = 0.5 * static_cast<double>(ext.size() - 1) / (ext.back() - ext.front());
  // 12.8 Hz undamped (vehicle.md section 6); the damper (zeta about 0.3 at the hop) lowers
  // the damped frequency by a few per cent.
  EXPECT_NEAR(f / 12.8, 1.0, 0.2) << f << " Hz";
  RecordProperty("hop_frequency_hz", std::to_string(f));
  std::printf("bump: front wheel hop %.2f Hz (predicted 12.8 Hz undamped), body heave %.1f mm, pitch %.2f deg\n", f,
              1e3 * zmax, pmax);
}

// Energy over the coupled launch (both couplings): the kinetic energy of every body and
// shaft, plus the half-shafts' spring energy, must equal the engine's work plus the work of
// every force element on the bodies (gravity, tires, coil-overs, drag: the work_meter's
// quadratures) minus the powertrain's losses (clutch heat, variator, final drive, shafts),
// to 1e-5 of the engine work. The clutch locks at 3.65 s, so the run covers both phases.
class CoupledLaunchEnergy : public ::testing::TestWithParam<std::pair<const char*, bool>> {};

TEST_P(CoupledLaunchEnergy, ClosesToOneHundredThousandthOfTheEngineWork) {
  const auto [file, ida] = GetParam();
  LoadedModel lm = loadModelFile(std::string(ODYN_SOURCE_DIR) + "/models/" + file);
  const Model& m = *lm.model;
  State s = settledState(m);
  DynamicSystem sys(m, LinearAlgebra::Sparse);
  auto energy = [&](const State& x) {
    double E = 0;
    for (const auto& b : m.bodies()) {
      if (b->isGround()) continue;
      const int o = b->velocityOffset();
      const Vec3 v = x.v.segment<3>(o), w = x.v.segment<3>(o + 3);
      E += 0.5 * b->mass() * v.squaredNorm() + 0.5 * w.dot(b->inertia() * w);
    }
    const Vec& J = sys.powertrain().inertia();
    for (int i = 0; i < J.size(); ++i) E += 0.5 * J[i] * x.z[i] * x.z[i];
    return E + sys.powertrain().potentialEnergy(x.t, x.z, x.modes);
  };
  const double E0 = energy(s);
  // (a) balances exactly, so its residual is the integration error: bounded at rtol 1e-9 (at
  // 1e-8 PECE's was 0.9e-9 to 1.2e-9 as the tire formula changed, too close to the bound; at
  // 1e-9 it is 6.5e-11, IDA's 6e-12).
  const bool halfShafts = std::string(file).find("halfshafts") != std::string::npos;
  const RunResult r = integratorFor(ida, halfShafts ? 1e-9 : 1e-8)->run(sys, s, 6.0, 6.0, nullptr, {});
  ASSERT_TRUE(r.completed) << r.message;
  ASSERT_EQ(r.events.size(), 1u);  // the clutch locked
  double engine = 0, forces = 0, losses = 0;
  for (const auto& e : m.powertrain())
    for (int q = 0; q < e->numStates(); ++q) {
      if (!e->isQuadrature(q)) continue;
      const double W = s.z[e->stateIndex(q)];
      if (e->kind() == "engine") engine += W;
      else if (e->kind() == "work_meter") forces += W;
      else losses += W;
    }
  const double dE = energy(s) - E0;
  EXPECT_GT(engine, 1e5);
  const double residual = (dE - (engine + forces - losses)) / engine;
  // (b): the 1e-5; the model's own imbalance is 1e-6 (the efficiency acts on the wheel
  // side only, docs/vehicle.md). (a): exact up to the integration, 1e-9.
  EXPECT_LT(std::abs(residual), halfShafts ? 1e-9 : 5e-6) << "engine " << engine << " J, force work " << forces << " J, losses " << losses
                                      << " J, energy change " << dE << " J";
  std::printf("energy (%s, %s): engine %.1f J, force work %.1f J, losses %.1f J, change %.1f J, residual %.2e\n", file,
              ida ? "ida" : "pece", engine, forces, losses, dE, residual);
}

INSTANTIATE_TEST_SUITE_P(Couplings, CoupledLaunchEnergy,
                         ::testing::Values(std::pair{"vehicle14_cvt.yaml", false},
                                           std::pair{"vehicle14_cvt_halfshafts.yaml", false}
#ifndef ODYN_SANITIZED  // IDA on the coupled car takes minutes under the sanitizers
                                           ,
                                           std::pair{"vehicle14_cvt.yaml", true},
                                           std::pair{"vehicle14_cvt_halfshafts.yaml", true}
#endif
                                           ),
                         [](const ::testing::TestParamInfo<std::pair<const char*, bool>>& i) {
                           return std::string(i.param.first).find("halfshafts") != std::string::npos
                                      ? std::string("a_") + (i.param.second ? "ida" : "pece")
                                      : std::string("b_") + (i.param.second ? "ida" : "pece");
                         });

// Braking from 80 km/h: once the pitch has settled, the deceleration is the brake torques
// over the loaded radii plus drag and rolling resistance, over the mass with the wheels'
// rotational inertia, a = (sum T_b / rho + D(v) + f_r m g) / (m + sum J_w / rho^2).
TEST(Braking, DecelerationMatchesTheBrakeTorquesAndTheCarPitchesNoseDown) {
  ChannelRecorder rec;
  rec.wanted = {"vehicle.speed", "vehicle.ax", "vehicle.pitch", "tire_fl.Fz", "tire_rl.Fz", "tire_fl.deflection",
                "tire_rl.deflection", "tire_fl.slip_ratio"};
  const RunResult r = runManeuver("vehicle14_braking.yaml", 80 / 3.6, 2.0, 0.01, rec, false);
  ASSERT_TRUE(r.completed) << r.message;
  const double t = 2.0, R0 = 0.3414, g = 9.80665, m = 1430.64, Jw = 0.91;
  const double rf = R0 - rec.at("tire_fl.deflection", t), rr = R0 - rec.at("tire_rl.deflection", t);
  const double v = rec.at("vehicle.speed", t);
  const double drag = 0.5 * 1.166 * 0.36 * 1.8 * v * v, rolling = 0.01144053 * m * g;
  const double F = 2 * 900 / rf + 2 * 350 / rr + drag + rolling;
  const double a = F / (m + 2 * Jw / (rf * rf) + 2 * Jw / (rr * rr));
  EXPECT_NEAR(-rec.at("vehicle.ax", t) / a, 1.0, 0.01) << "ax " << rec.at("vehicle.ax", t) << " predicted " << -a;
  // Load transfer m a h / L to the front axle (h = 0.530 m, L = 2.57 m; vehicle.md section 3).
  const double dF = m * a * 0.530 / 2.57 / 2;
  EXPECT_NEAR(rec.at("tire_fl.Fz", t) - 4279.1, dF, 0.1 * dF);
  EXPECT_GT(rec.at("vehicle.pitch", t), 0.3 * M_PI / 180);  // ISO: nose down positive (rad)
  EXPECT_LT(rec.at("tire_fl.slip_ratio", t), 0.0);  // braking slip
  EXPECT_GT(rec.at("tire_fl.slip_ratio", t), -0.1); // well below the friction peak: no lock
  std::printf("braking: ax %.4f m/s^2 (predicted %.4f), front load %+.0f N (predicted %+.0f), pitch %.2f deg\n",
              rec.at("vehicle.ax", t), -a, rec.at("tire_fl.Fz", t) - 4279.1, dF, rec.at("vehicle.pitch", t) * 180 / M_PI);
}
