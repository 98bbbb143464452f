// The torque converter (issue 11's proof element): its torques against the closed form of
// the capacity-factor model, energy closure over a launch with the converter in place of the
// CVT model's wet clutch, the lock-up, and its input checks.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "odyn/core/Error.h"
#include "odyn/integrators/IdaIntegrator.h"
#include "odyn/integrators/PeceIntegrator.h"
#include "odyn/io/ModelFile.h"
#include "odyn/powertrain/Driveline.h"
#include "odyn/powertrain/TorqueConverter.h"
#include "odyn/system/DynamicSystem.h"
#include "odyn/system/Model.h"

using namespace odyn;

namespace {
constexpr double kRpm = 30.0 / std::numbers::pi;  // rad/s -> rpm

// A converter between two free shafts, for the closed-form checks.
struct Bench {
  Model m;
  const TorqueConverter* tc = nullptr;
  Bench() {
    m.add<Shaft>("pump", 0.1);
    m.add<Shaft>("turbine", 0.1);
    tc = &m.add<TorqueConverter>("tc", defaultTorqueConverter(), "pump", "turbine");
    m.finalize();
  }
};
}  // namespace

// With the default tables (K and TR at SR 0, 0.2, 0.4, 0.6, 0.8, 0.87, 0.95).
TEST(TorqueConverter, TorquesFollowTheCapacityFactorModel) {
  Bench b;
  auto at = [&](double wp, double wt) { return b.tc->hydrodynamic(wp, wt); };
  // Stall: T_p = (N/K(0))^2, T_t = 2.1 T_p.
  const double w = 2000 / kRpm;
  auto stall = at(w, 0.0);
  EXPECT_NEAR(-stall.input, std::pow(2000 / 135.0, 2), 1e-9);
  EXPECT_NEAR(stall.output, 2.1 * std::pow(2000 / 135.0, 2), 1e-9);
  // SR 0.5: K = 140, TR = 1.475 (linear between the points).
  auto half = at(w, 0.5 * w);
  EXPECT_NEAR(-half.input, std::pow(2000 / 140.0, 2), 1e-9);
  EXPECT_NEAR(half.output / -half.input, 1.475, 1e-12);
  // Beyond the tables' last SR (0.95) the torque fades linearly to zero at 1.
  auto fade = at(w, 0.975 * w);
  EXPECT_NEAR(-fade.input, 0.5 * std::pow(2000 / 260.0, 2), 1e-9);
  EXPECT_NEAR(fade.output, -fade.input, 1e-12);
  auto coupled = at(w, w);
  EXPECT_EQ(coupled.input, 0.0);
  EXPECT_EQ(coupled.output, 0.0);
  // Coasting (the turbine faster): the turbine drives with SR' = w_p / w_t as a coupling.
  auto coast = at(0.5 * w, w);
  EXPECT_NEAR(coast.output, -std::pow(2000 / 140.0, 2), 1e-9);
  EXPECT_NEAR(coast.input, -coast.output, 1e-12);
  // Both shafts reversed: the torques reverse.
  auto reversed = at(-w, -0.5 * w);
  EXPECT_NEAR(reversed.input, -half.input, 1e-9);
  EXPECT_NEAR(reversed.output, -half.output, 1e-9);
  // Continuous through SR = 1 from both sides.
  for (double eps : {1e-3, 1e-6}) {
    EXPECT_LT(std::abs(at(w, (1 - eps) * w).input), 2 * eps / 0.05 * std::pow(2000 / 260.0, 2));
    EXPECT_LT(std::abs(at(w, w / (1 - eps)).input), 2 * eps / 0.05 * std::pow(2000 / 260.0, 2) / std::pow(1 - eps, 2));
  }
}

// Engine work = kinetic energy + every loss (the converter's heat among them) over the
// launch of models/cvt_powertrain_torque_converter.yaml, with both integrators; the lock-up
// clutch locks once its capacity rises (from 6 s).
TEST(TorqueConverter, ReplacesTheWetClutchInTheCvtModelAndEnergyCloses) {
  LoadedModel lm = loadModelFile(std::string(ODYN_SOURCE_DIR) + "/models/cvt_powertrain_torque_converter.yaml");
  const Model& m = *lm.model;
  for (int k : {0, 1}) {
    IntegratorOptions o;
    o.rtol = o.atol = 1e-10;
    std::unique_ptr<Integrator> integ;
    if (k == 0) integ = std::make_unique<PeceIntegrator>(o);
    else integ = std::make_unique<IdaIntegrator>(o, LinearAlgebra::Sparse);
    DynamicSystem sys(m, LinearAlgebra::Sparse);
    State s = m.initialState();
    const Vec z0 = s.z;
    const RunResult r = integ->run(sys, s, 20.0, 20.0, nullptr, {});
    ASSERT_TRUE(r.completed) << r.message;
    const Vec& J = sys.powertrain().inertia();
    double ke = 0, ke0 = 0, work = 0, losses = 0, heat = 0;
    for (int i = 0; i < J.size(); ++i) {
      ke += 0.5 * J[i] * s.z[i] * s.z[i];
      ke0 += 0.5 * J[i] * z0[i] * z0[i];
    }
    for (const auto& e : m.powertrain())
      for (int q = 0; q < e->numStates(); ++q) {
        if (!e->isQuadrature(q)) continue;
        if (e->name() == "engine") work += s.z[e->stateIndex(q)];
        else losses += s.z[e->stateIndex(q)];
        if (e->name() == "converter") heat = s.z[e->stateIndex(q)];
      }
    EXPECT_GT(work, 1e6);
    EXPECT_GT(heat, 1e3) << "the converter slips during the launch";
    EXPECT_NEAR((ke - ke0 + losses) / work, 1.0, 1e-6) << "integrator " << k << ": work " << work << " J, losses " << losses;
    bool locked = false;
    for (const auto& ev : r.events)
      if (ev.t > 6.0 && ev.t < 8.0) locked = true;
    EXPECT_TRUE(locked) << "no lock-up between 6 and 8 s";
    const auto* tc = dynamic_cast<const TorqueConverter*>(findPowertrainElement(m, "converter"));
    ASSERT_NE(tc, nullptr);
    EXPECT_EQ(s.modes[static_cast<std::size_t>(tc->modeOffset())], TorqueConverter::kLocked);
  }
}

TEST(TorqueConverter, RejectsTablesOutsideTheSpeedRatioRange) {
  const std::string file = ::testing::TempDir() + "/bad_converter.yaml";
  std::ofstream(file) << "powertrain:\n"
                         "  - {name: e, type: shaft, inertia: 0.1}\n"
                         "  - {name: t, type: shaft, inertia: 0.1}\n"
                         "  - name: tc\n"
                         "    type: torque_converter\n"
                         "    input: e\n"
                         "    output: t\n"
                         "    capacity_factor: {speed_ratio: [0, 0.5, 1.0], value: [130, 140, 300]}\n"
                         "    torque_ratio: {speed_ratio: [0, 0.5, 1.0], value: [2, 1.5, 1]}\n";
  try {
    loadModelFile(file);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("'tc'"), std::string::npos) << w;
    EXPECT_NE(w.find("end below 1"), std::string::npos) << w;
    EXPECT_NE(w.find(":4:"), std::string::npos) << w;
  }
}
