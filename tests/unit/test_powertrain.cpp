// The relative-coordinate powertrain: analytic drivetrains, clutch lock-up and break-away
// events, the locked-clutch oracle with a changing ratio (powertrain.md section 3), the
// Table 2 wide-open-throttle launch against the plausibility bands of section 6, and
// parameter validation.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "odyn/core/Error.h"
#include "odyn/integrators/IdaIntegrator.h"
#include "odyn/integrators/PeceIntegrator.h"
#include "odyn/models/CvtPowertrain.h"
#include "odyn/powertrain/Clutch.h"
#include "odyn/powertrain/Cvt.h"
#include "odyn/powertrain/Driver.h"
#include "odyn/powertrain/Engine.h"
#include "odyn/io/ModelFile.h"
#include "TestFiles.h"

using namespace odyn;

namespace {

struct Recorder final : OutputSink {
  std::vector<State> states;
  void output(const State& s, DynamicSystem&) override { states.push_back(s); }
};

std::unique_ptr<Integrator> integrator(int k, double tol) {
  IntegratorOptions o;
  o.rtol = tol;
  o.atol = tol;
  if (k == 0) return std::make_unique<PeceIntegrator>(o);
  return std::make_unique<IdaIntegrator>(o, k == 1 ? LinearAlgebra::Dense : LinearAlgebra::Sparse);
}

template <class T>
const T& element(const Model& m, const char* name) {
  return dynamic_cast<const T&>(*findPowertrainElement(m, name));
}

}  // namespace

class PowertrainIntegrators : public ::testing::TestWithParam<int> {};

TEST_P(PowertrainIntegrators, LockedFixedRatioDrivetrainMatchesClosedForm) {
  // Constant torque T on a shaft J geared (n) to rigid wheels; quadratic drag only:
  // m_eq v' = F - c v^2, v = v_inf tanh(t sqrt(F c) / m_eq).
  const double T = 150, J = 0.2, n = 8.0;
  LumpedVehicleParameters vp;
  vp.rollingResistance = 0;
  vp.rigidTire = true;
  Model m;
  m.add<Shaft>("motor", J);
  m.add<TorqueSource>("torque", "motor", constant(T));
  m.add<LumpedVehicle>("vehicle", vp);
  m.add<GearTie>("gear", "motor", "vehicle", n);
  m.finalize();
  DynamicSystem sys(m, LinearAlgebra::Sparse);
  State s = m.initialState();
  Recorder rec;
  const RunResult r = integrator(GetParam(), 1e-12)->run(sys, s, 20.0, 0.5, &rec, {});
  ASSERT_TRUE(r.completed) << r.message;
  const double rr = vp.tireRadius, Jw = vp.wheelInertia;
  const double meq = vp.mass + 4 * Jw / (rr * rr) + J * n * n / (rr * rr);
  const double F = T * n / rr, c = 0.5 * vp.airDensity * vp.dragCoefficient * vp.frontalArea;
  const int iv = element<LumpedVehicle>(m, "vehicle").stateIndex(0);
  for (const State& x : rec.states) {
    const double v = std::sqrt(F / c) * std::tanh(x.t * std::sqrt(F * c) / meq);
    EXPECT_NEAR(x.z[iv], v, 1e-8 * std::max(v, 1.0)) << "t = " << x.t;
  }
}

TEST_P(PowertrainIntegrators, SlippingClutchLocksAndBreaksAwayAtTheAnalyticTimes) {
  // Input J1 driven by T1(t) = 50 + 20 t, output J2 loaded by -20 N m, clutch capacity
  // 100 N m. Slip: dw = 100 - 410 t + 50 t^2 -> lock at its root. Locked: the clutch carries
  // lambda = (J2 T1 - J1 TL)/(J1 + J2) = 100 when T1 = 132, at t = 4.1 s: break-away.
  const double J1 = 0.2, J2 = 0.5, Tcap = 100;
  Model m;
  m.add<Shaft>("in", J1, 0.0, 100.0);
  m.add<Shaft>("out", J2);
  m.add<TorqueSource>("drive", "in", linear(50, 20));
  m.add<TorqueSource>("load", "out", constant(-20));
  WetClutchParameters cp;
  WetClutch probe("probe", cp, "in", "out");
  cp.fixedPressure = Tcap / (cp.friction * cp.faces * probe.area() * probe.meanRadius());
  auto& clutch = m.add<WetClutch>("clutch", cp, "in", "out");
  m.finalize();
  DynamicSystem sys(m, LinearAlgebra::Sparse);
  State s = m.initialState();
  Recorder rec;
  const RunResult r = integrator(GetParam(), 1e-11)->run(sys, s, 5.0, 0.01, &rec, {});
  ASSERT_TRUE(r.completed) << r.message;
  const double tLock = (410 - std::sqrt(410.0 * 410 - 4 * 50 * 100)) / (2 * 50);
  ASSERT_GE(r.events.size(), 2u);
  EXPECT_EQ(r.events[0].name, "clutch#0");
  EXPECT_NEAR(r.events[0].t, tLock, 1e-9);
  EXPECT_EQ(r.events[1].name, "clutch#1");
  EXPECT_NEAR(r.events[1].t, 4.1, 1e-9);
  const int iIn = element<Shaft>(m, "in").stateIndex(0), iOut = element<Shaft>(m, "out").stateIndex(0);
  for (const State& x : rec.states) {
    const double dw = x.z[iIn] - x.z[iOut];
    if (x.t < tLock - 1e-6) {
      EXPECT_NEAR(dw, 100 - 410 * x.t + 50 * x.t * x.t, 1e-7) << x.t;
    } else if (x.t > tLock + 1e-6 && x.t < 4.1 - 1e-6) {
      EXPECT_NEAR(dw, 0.0, 1e-9) << x.t;
      // The multiplier equals the hand-computed clutch torque.
      Vec zdot, lam;
      sys.setModes(x.modes);
      sys.powertrainRates(x.t, x.z, zdot, lam);
      EXPECT_NEAR(lam[clutch.rowIndex(0)], (J2 * (50 + 20 * x.t) + J1 * 20) / (J1 + J2), 1e-9) << x.t;
    } else if (x.t > 4.1 + 1e-6) {
      EXPECT_GT(dw, 0.0) << x.t;  // slipping forward again
    }
  }
}

// A pressure source written here, not a clutch actuator: the wet clutch depends on the
// PressureSource capability only. Constant 2 bar, latched (its own mode) when told the clutch
// has locked. J1 at 100 rad/s against J2 at rest: lock at t = 100 / (Tcap (1/J1 + 1/J2)).
class ConstantPressure final : public PowertrainElement, public PressureSource {
 public:
  using PowertrainElement::PowertrainElement;
  std::string_view kind() const override { return "constant_pressure"; }
  int numModes() const override { return 1; }
  double pressure(const PowertrainContext&) const override { return 2e5; }
  void onCouplingLocked(std::vector<int>& modes) const override { modes[static_cast<std::size_t>(modeOffset())] = 1; }
};

TEST_P(PowertrainIntegrators, AClutchTakesAnyPressureSourceAndTellsItWhenItLocks) {
  const double J1 = 0.2, J2 = 0.5;
  Model m;
  m.add<Shaft>("in", J1, 0.0, 100.0);
  m.add<Shaft>("out", J2);
  const auto& source = m.add<ConstantPressure>("supply");
  WetClutchParameters cp;
  cp.actuator = "supply";
  const auto& clutch = m.add<WetClutch>("clutch", cp, "in", "out");
  m.finalize();
  const double Tcap = cp.friction * cp.faces * 2e5 * clutch.area() * clutch.meanRadius();
  DynamicSystem sys(m, LinearAlgebra::Sparse);
  State s = m.initialState();
  EXPECT_EQ(s.modes[static_cast<std::size_t>(source.modeOffset())], 0);
  const RunResult r = integrator(GetParam(), 1e-10)->run(sys, s, 1.0, 0.1, nullptr, {});
  ASSERT_TRUE(r.completed) << r.message;
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].name, "clutch#0");
  EXPECT_NEAR(r.events[0].t, 100 / (Tcap * (1 / J1 + 1 / J2)), 1e-8);
  EXPECT_EQ(s.modes[static_cast<std::size_t>(source.modeOffset())], 1);
}

TEST(PowertrainValidation, APeerWithoutTheCapabilityIsNamed) {
  Model m;
  m.add<Shaft>("crank", 0.1);
  m.add<Engine>("engine", EngineParameters{}, "crank");
  try {
    m.finalize();
    FAIL() << "an engine whose throttle is a shaft was accepted";
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()), "engine 'engine': 'crank' is a shaft, not a throttle");
  }
}

std::string powertrainIntegratorName(const ::testing::TestParamInfo<int>& i) {
  static const char* const names[] = {"pece", "ida_dense", "ida_sparse"};
  return names[i.param];
}
INSTANTIATE_TEST_SUITE_P(All, PowertrainIntegrators, ::testing::Values(0, 1, 2), powertrainIntegratorName);

TEST(Powertrain, LockedClutchOracleHoldsWithAChangingRatioAndNeedsTheRheonomicTerm) {
  // powertrain.md section 3: J_eq w_w' = eta i i_f T_e - eta (J_e + J_p) i i' i_f^2 w_w - F_x r,
  // J_eq = 2 J_w + eta_fd i_f^2 [eta_cvt i^2 (J_e + J_p) + J_s], at states with the clutch
  // locked and the ratio moving.
  auto model = models::cvtPowertrain();
  const Model& m = *model;
  DynamicSystem sys(m, LinearAlgebra::Sparse);
  const auto& clutch = element<WetClutch>(m, "clutch");
  const auto& cvt = element<Variator>(m, "cvt");
  const auto& veh = element<LumpedVehicle>(m, "vehicle");
  const auto& eng = element<Engine>(m, "engine");
  std::vector<int> modes = m.initialModes();
  modes[static_cast<std::size_t>(clutch.modeOffset())] = 1;
  sys.setModes(modes);
  const double Je = 0.0984, Jp = 0.03, Js = 0.04, Jw = 0.91, f = 3.611, ecvt = 0.9, efd = 0.97, r = 0.286;
  double worst = 0, withoutTerm = 0;
  for (double i : {2.2, 1.5, 0.8}) {
    for (double ww : {30.0, 80.0}) {
      Vec z = m.initialPowertrainStates();
      z[cvt.stateIndex(2)] = i;
      z[veh.stateIndex(2)] = ww;
      z[veh.stateIndex(0)] = ww * r * 0.97;
      z[cvt.stateIndex(1)] = f * ww;
      z[cvt.stateIndex(0)] = i * f * ww;
      z[eng.stateIndex(0)] = i * f * ww;
      z[eng.stateIndex(1)] = 150.0;
      Vec zdot, lam;
      sys.powertrainRates(0.0, z, zdot, lam);
      const PowertrainContext ctx = sys.powertrain().context(0.0, z, modes, &lam, &zdot, nullptr);
      const double di = cvt.ratioRate(ctx);
      ASSERT_GT(std::abs(di), 0.1);  // the ratio is moving (target from the controller)
      const double Fx = veh.forces(ctx).Fx;
      const double eta = ecvt * efd;
      const double Jeq = 2 * Jw + efd * f * f * (ecvt * i * i * (Je + Jp) + Js);
      const double rhs = eta * i * f * 150.0 - eta * (Je + Jp) * i * di * f * f * ww - Fx * r;
      const double rhsNoTerm = eta * i * f * 150.0 - Fx * r;
      worst = std::max(worst, std::abs(Jeq * zdot[veh.stateIndex(2)] - rhs) / std::abs(rhs));
      withoutTerm = std::max(withoutTerm, std::abs(Jeq * zdot[veh.stateIndex(2)] - rhsNoTerm) / std::abs(rhsNoTerm));
    }
  }
  EXPECT_LT(worst, 1e-8);
  EXPECT_GT(withoutTerm, 1e-3);  // dropping gamma = i' w_s would be detected
}

TEST(Powertrain, WideOpenThrottleLaunchFallsInsideThePlausibilityBands) {
  auto model = models::cvtPowertrain();
  const Model& m = *model;
  const auto& eng = element<Engine>(m, "engine");
  const auto& veh = element<LumpedVehicle>(m, "vehicle");
  const auto& cvt = element<Variator>(m, "cvt");
  std::vector<Recorder> recs(2);
  std::vector<RunResult> res;
  for (int k = 0; k < 2; ++k) {
    DynamicSystem sys(m, LinearAlgebra::Sparse);
    State s = m.initialState();
    res.push_back(integrator(k == 0 ? 0 : 2, 1e-9)->run(sys, s, 20.0, 0.01, &recs[static_cast<std::size_t>(k)], {}));
    ASSERT_TRUE(res.back().completed) << res.back().message;
  }
  const auto& S = recs[0].states;
  DynamicSystem sys(m, LinearAlgebra::Sparse);
  const double rpm = 30 / std::numbers::pi;
  double peakRpm = 0, tPeak = 0, maxAfterUpshift = 0, peakAx = 0, tLeave = -1;
  double plateauTe = 0, plateauAxMin = 1e9, plateauAxMax = 0, slipRpmMin = 1e9, slipRpmMax = 0;
  const double tLock = res[0].events.at(0).t;
  for (const State& x : S) {
    const double Ne = x.z[eng.stateIndex(0)] * rpm;
    Vec zdot, lam;
    sys.setModes(x.modes);
    sys.powertrainRates(x.t, x.z, zdot, lam);
    const double ax = zdot[veh.stateIndex(0)] / 9.80665;
    if (x.t < 1.0 && Ne > peakRpm) { peakRpm = Ne; tPeak = x.t; }
    if (x.t > 1.5 && x.t < tLock - 0.2) { slipRpmMin = std::min(slipRpmMin, Ne); slipRpmMax = std::max(slipRpmMax, Ne); }
    if (x.t > 1.0) peakAx = std::max(peakAx, ax);
    if (x.t > tLock + 0.5 && tLeave < 0) { plateauAxMin = std::min(plateauAxMin, ax); plateauAxMax = std::max(plateauAxMax, ax); }
    if (tLeave < 0 && x.z[cvt.stateIndex(2)] < 2.45) tLeave = x.t;
    if (tLeave > 0) maxAfterUpshift = std::max(maxAfterUpshift, Ne);
    if (x.t > 1.0) plateauTe = std::max(plateauTe, x.z[eng.stateIndex(1)]);
  }
  EXPECT_GT(peakRpm, 2500); EXPECT_LT(peakRpm, 4100);          // engine flare
  EXPECT_LT(tPeak, 1.0);
  EXPECT_GT(slipRpmMin, 2000); EXPECT_LT(slipRpmMax, 3300);    // slip plateau
  EXPECT_GT(tLock, 1.5); EXPECT_LT(tLock, 4.0);                // clutch lock
  EXPECT_GT(plateauTe, 160); EXPECT_LT(plateauTe, 186);        // torque plateau
  EXPECT_GT(plateauAxMin, 0.25); EXPECT_LT(plateauAxMax, 0.36);// low-ratio acceleration
  EXPECT_LT(peakAx, 0.5);
  EXPECT_LE(maxAfterUpshift, 6500);
  EXPECT_GT(tLeave, 5.0); EXPECT_LT(tLeave, 8.0);
  // PECE and IDA agree on engine torque and vehicle speed.
  ASSERT_EQ(recs[0].states.size(), recs[1].states.size());
  double dT = 0, dV = 0;
  for (std::size_t k = 0; k < S.size(); ++k) {
    const State &a = S[k], &b = recs[1].states[k];
    if (std::abs(a.t - tLock) < 0.02) continue;  // the event instant itself
    dT = std::max(dT, std::abs(a.z[eng.stateIndex(1)] - b.z[eng.stateIndex(1)]) / 185.0);
    dV = std::max(dV, std::abs(a.z[veh.stateIndex(0)] - b.z[veh.stateIndex(0)]) / std::max(1.0, std::abs(a.z[veh.stateIndex(0)])));
  }
  EXPECT_LT(dT, 1e-4);
  EXPECT_LT(dV, 1e-4);
  EXPECT_NEAR(res[0].events[0].t, res[1].events[0].t, 1e-5);
}

TEST(Powertrain, EnergyClosesOverAWideOpenThrottleLaunch) {
  // Engine work = kinetic energy of every shaft and of the car + clutch heat + variator and
  // final-drive losses + tire slip + drag + rolling resistance (+ brakes, grade), all
  // integrated as quadrature states, over 20 s, with both integrators.
  auto model = models::cvtPowertrain();
  const Model& m = *model;
  for (int k : {0, 2}) {
    DynamicSystem sys(m, LinearAlgebra::Sparse);
    State s = m.initialState();
    const Vec z0 = s.z;
    const RunResult r = integrator(k, 1e-10)->run(sys, s, 20.0, 20.0, nullptr, {});
    ASSERT_TRUE(r.completed) << r.message;
    const Vec& J = sys.powertrain().inertia();
    double ke = 0, ke0 = 0, work = 0, losses = 0;
    for (int i = 0; i < J.size(); ++i) {
      ke += 0.5 * J[i] * s.z[i] * s.z[i];
      ke0 += 0.5 * J[i] * z0[i] * z0[i];
    }
    for (const auto& e : m.powertrain())
      for (int q = 0; q < e->numStates(); ++q) {
        if (!e->isQuadrature(q)) continue;
        if (e->name() == "engine") work += s.z[e->stateIndex(q)];
        else losses += s.z[e->stateIndex(q)];
      }
    EXPECT_GT(work, 1e6);
    EXPECT_NEAR((ke - ke0 + losses) / work, 1.0, 1e-6) << "integrator " << k << ": work " << work << " J, KE "
                                                        << ke - ke0 << " J, losses " << losses << " J";
  }
}

TEST(Powertrain, SpeedFollowingDriverHoldsTheTargetWithoutWindup) {
  // The Table 2 car with the PI driver following 0 -> 60 km/h: the pedal saturates during
  // the launch; with back-calculation anti-windup the speed then settles on the target
  // instead of overshooting by the wound-up integral.
  models::CvtPowertrainOptions o;
  o.speedTarget = std::make_shared<SmoothStep>(0.0, 0.0, 1.0, 60 / 3.6);
  auto model = models::cvtPowertrain(o);
  const Model& m = *model;
  DynamicSystem sys(m, LinearAlgebra::Sparse);
  State s = m.initialState();
  Recorder rec;
  const RunResult r = integrator(0, 1e-8)->run(sys, s, 40.0, 0.1, &rec, {});
  ASSERT_TRUE(r.completed) << r.message;
  const auto& veh = element<LumpedVehicle>(m, "vehicle");
  const auto& drv = element<Driver>(m, "driver");
  double vmax = 0, pedalMax = 0;
  for (const State& x : rec.states) {
    vmax = std::max(vmax, x.z[veh.stateIndex(0)]);
    Vec zdot, lam;
    sys.setModes(x.modes);
    sys.powertrainRates(x.t, x.z, zdot, lam);
    pedalMax = std::max(pedalMax, drv.pedal(sys.powertrain().context(x.t, x.z, x.modes, &lam, &zdot, nullptr)));
  }
  const double target = 60 / 3.6;
  EXPECT_NEAR(pedalMax, 1.0, 1e-12);                            // it did saturate
  EXPECT_LT(vmax, target * 1.10);                               // no wind-up overshoot
  EXPECT_NEAR(s.z[veh.stateIndex(0)], target, 0.01 * target);   // settled on the target
}

namespace {
std::string buildError(const std::function<void(Model&)>& f) {
  Model m;
  try {
    f(m);
    m.finalize();
  } catch (const ModelError& e) {
    return e.what();
  } catch (const std::invalid_argument& e) {
    return std::string("invalid_argument: ") + e.what();
  }
  return "(no error)";
}
}  // namespace

TEST(PowertrainValidation, BadParametersNameTheElementAndParameter) {
  EXPECT_EQ(buildError([](Model& m) { m.add<Shaft>("flywheel", -0.1); }),
            "shaft 'flywheel': inertia must be positive, got -0.100000 kg m^2");
  EXPECT_NE(buildError([](Model& m) {
              m.add<Shaft>("a", 0.1);
              m.add<Shaft>("b", 0.1);
              WetClutchParameters p;
              p.faces = 0;
              m.add<WetClutch>("clutch", p, "a", "b");
            }).find("wet_clutch 'clutch': number of friction faces must be positive, got 0"),
            std::string::npos);
  EXPECT_NE(buildError([](Model& m) {
              VariatorParameters p;
              p.initialRatio = 3.0;
              m.add<Variator>("cvt", p);
            }).find("cvt_variator 'cvt': initial ratio 3.000000 is outside the limits"),
            std::string::npos);
  EXPECT_NE(buildError([](Model&) { Table2D({0, 0.5, 0.4}, {1000, 2000}, {{1, 2}, {3, 4}, {5, 6}}); })
                .find("first axis is not strictly increasing at point 3"),
            std::string::npos);
  EXPECT_EQ(buildError([](Model& m) { m.add<TorqueSource>("t", "nowhere", constant(1)); }),
            "torque_source 't': refers to shaft 'nowhere', which does not exist");
}

// The clutch actuator's latch lets go when a car braking to a stop drags the engine below
// unlatch_rpm through the locked clutch: the pressure command follows the engine speed again
// (zero below N_0), the clutch breaks away and the engine returns to its idle speed. With the
// latch kept (unlatch_rpm 0), the same stop drags the engine down to a stall.
TEST(Powertrain, BrakingToAStopUnlatchesTheClutchAndTheEngineIdles) {
  auto modelText = [](const char* unlatch) {
    return std::string("odyn: 1\nname: stop\npowertrain:\n"
        "  - {name: driver, type: driver, pedal: {table: {t: [0, 8, 8.3], value: [1, 1, 0], interpolation: linear}},\n"
        "     brake: {table: {t: [0, 8.3, 8.6], value: [0, 0, 0.4], interpolation: linear}}}\n"
        "  - {name: throttle, type: throttle, driver: driver, engine: engine, time_constant: 0.15}\n"
        "  - {name: engine, type: engine, throttle: throttle, inertia: 0.0984, torque_time_constant: 0.1}\n"
        "  - {name: clutch_actuator, type: clutch_actuator, engine: engine, clutch: clutch, unlatch_rpm: ") + unlatch + "}\n"
        "  - {name: clutch, type: wet_clutch, input: engine, output: cvt, output_port: primary, actuator: clutch_actuator}\n"
        "  - {name: tcu, type: ratio_controller, driver: driver, clutch: clutch, variator: cvt, min_ratio: 0.442, max_ratio: 2.455}\n"
        "  - {name: cvt, type: cvt_variator, controller: tcu, time_constant: 0.8, efficiency: 0.90, min_ratio: 0.442, max_ratio: 2.455}\n"
        "  - {name: final_drive, type: final_drive, input: cvt, input_port: secondary, wheels: vehicle, ratio: 3.611, efficiency: 0.97}\n"
        "  - {name: vehicle, type: lumped_vehicle, driver: driver, mass: 1310.84, drag_coefficient: 0.36, frontal_area: 1.8,\n"
        "     rolling_resistance: 0.01144053, tire_radius: 0.286, wheel_inertia: 0.91, road_mu: 0.85}\n";
  };
  for (const char* unlatch : {"1000", "0"}) {
    LoadedModel lm = loadModelFile(test::writeTestModel("powertrain", std::string("stop_") + unlatch, modelText(unlatch)));
    const Model& m = *lm.model;
    const auto& eng = element<Engine>(m, "engine");
    const auto& veh = element<LumpedVehicle>(m, "vehicle");
    DynamicSystem sys(m, LinearAlgebra::Sparse);
    State s = m.initialState();
    Recorder rec;
    const RunResult r = integrator(0, 1e-8)->run(sys, s, 20.0, 0.01, &rec, {});
    ASSERT_TRUE(r.completed) << r.message;
    const double rpm = 30 / std::numbers::pi;
    double minRpmAfterBrake = 1e9, speedAtBrake = 0;
    for (const State& x : rec.states) {
      if (std::abs(x.t - 8.3) < 0.005) speedAtBrake = x.z[veh.stateIndex(0)];
      if (x.t > 8.3) minRpmAfterBrake = std::min(minRpmAfterBrake, x.z[eng.stateIndex(0)] * rpm);
    }
    EXPECT_GT(speedAtBrake, 15.0) << unlatch;  // the launch locked the clutch and got going
    EXPECT_LT(std::abs(s.z[veh.stateIndex(0)]), 0.05) << unlatch;  // stopped
    bool unlatched = false;
    for (const auto& e : r.events) unlatched = unlatched || e.name.find("clutch_actuator") != std::string::npos;
    if (std::string(unlatch) == "1000") {
      EXPECT_TRUE(unlatched);
      // The pressure's 0.2 s lag lets the engine dip (to 370 rpm at 10.0 s, when the clutch
      // breaks away) before the idle control brings it back.
      EXPECT_GT(minRpmAfterBrake, 300.0);
      EXPECT_NEAR(s.z[eng.stateIndex(0)] * rpm, 750.0, 50.0);  // back at idle
    } else {
      EXPECT_FALSE(unlatched);
      EXPECT_LT(minRpmAfterBrake, 100.0);  // stalled: 8 rpm, the car held creeping by the engine
    }
  }
}
