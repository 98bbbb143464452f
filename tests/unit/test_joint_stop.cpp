// Joint stops (issue 19): a pendulum released from the horizontal onto a revolute stop at its
// lowest point, and a block sliding into a translational stop, rebound with the coefficient
// of restitution of the linear spring-damper contact, exp(-pi zeta / sqrt(1 - zeta^2)); the
// contact and the release are events of the run. Both integrators.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "odyn/integrators/Scenario.h"
#include "odyn/io/ModelFile.h"
#include "odyn/system/Channels.h"

using namespace odyn;

namespace {

constexpr double g0 = 9.80665;

std::string writeModel(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "odyn_stop_" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

// The smallest value of a channel after time t0, and the events of the run.
struct Watch final : OutputSink {
  Watch(const Model& m, const std::string& channel, double t0) : set(m), k(set.find(channel)), t0(t0) {}
  void output(const State& s, DynamicSystem& sys) override {
    set.evaluate(s, sys, row);
    if (s.t >= t0) least = std::min(least, row[static_cast<std::size_t>(k)]);
  }
  ChannelSet set;
  int k;
  double t0, least = INFINITY;
  std::vector<double> row;
};

double restitution(double k, double c, double m) {
  const double zeta = c / (2 * std::sqrt(k * m));
  return std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta));
}

RunResult runModel(const std::string& path, const std::string& integrator, double tEnd, Watch*& watch,
                   const std::string& channel, double t0, std::unique_ptr<Watch>& owner, LoadedModel& lm) {
  lm = loadModelFile(path);
  owner = std::make_unique<Watch>(*lm.model, channel, t0);
  watch = owner.get();
  IntegratorOptions o;
  o.rtol = o.atol = 1e-10;
  DynamicSystem sys(*lm.model, LinearAlgebra::Sparse);
  State s = lm.model->initialState();
  return makeIntegrator(integrator, o)->run(sys, s, tEnd, 1e-4, watch, {});
}

int eventsNamed(const RunResult& r, const std::string& name) {
  int n = 0;
  for (const EventRecord& e : r.events) n += e.name == name;
  return n;
}

}  // namespace

class JointStopRestitution : public ::testing::TestWithParam<std::string> {};

// The arm (1 kg, CoM 1 m from the hinge, Iyy 0.1: J = 1.1 kg m^2) hangs at angle 0 and is
// released at -90 deg; the stop (upper limit 0) takes it at its lowest point, where gravity
// adds m g l to the contact's stiffness. It rises back to theta1 with 1 - cos(theta1) = e^2.
TEST_P(JointStopRestitution, APendulumReboundsAsTheLinearContactPredicts) {
  const double J = 1.1, k = 2000.0, zeta = 0.1, c = 2 * zeta * std::sqrt(k * J);
  const std::string path = writeModel("pendulum",
      "odyn: 1\nname: stop_pendulum\ngravity: [0, 0, -9.80665]\n"
      "ground:\n  markers: [{name: P, point: [0, 0, 0], z_axis: [0, 1, 0], x_axis: [0, 0, -1]}]\n"
      "bodies:\n  - {name: arm, mass: 1.0, inertia: [0.1, 0.1, 0.1], position: [1, 0, 0],\n"
      "     markers: [{name: pivot, point: [-1, 0, 0], z_axis: [0, 1, 0], x_axis: [1, 0, 0]}]}\n"
      "joints:\n  - {name: hinge, type: revolute, i: ground.P, j: arm.pivot}\n"
      "forces:\n  - {name: stop, type: joint_stop, i: ground.P, j: arm.pivot, upper: 0, stiffness: " + std::to_string(k) +
      ", damping: " + std::to_string(c) + "}\n");
  LoadedModel lm;
  std::unique_ptr<Watch> owner;
  Watch* w = nullptr;
  const RunResult r = runModel(path, GetParam(), 1.3, w, "stop.angle", 0.7, owner, lm);
  ASSERT_TRUE(r.completed) << r.message;
  const double theta1 = -w->least;
  const double e = std::sqrt(1 - std::cos(theta1));
  const double predicted = restitution(k + 1.0 * g0 * 1.0, c, J);
  EXPECT_NEAR(e / predicted, 1.0, 0.01) << "rebound " << theta1 << " rad";
  EXPECT_EQ(eventsNamed(r, "stop#1"), 2) << "contact and release";
  std::printf("%s: restitution %.5f, predicted %.5f (%+.2e), %ld steps\n", GetParam().c_str(), e, predicted,
              e / predicted - 1, r.stats.steps);
}

// A 2 kg block on a rail along z at 1 m/s into a stop at travel -0.05 m (no gravity).
TEST_P(JointStopRestitution, ABlockReboundsFromATranslationalStop) {
  const double m = 2.0, k = 5.0e4, c = 2 * 0.2 * std::sqrt(k * m), v0 = 1.0;
  const std::string path = writeModel("block",
      "odyn: 1\nname: stop_block\ngravity: [0, 0, 0]\n"
      "ground:\n  markers: [{name: O, point: [0, 0, 0]}]\n"
      "bodies:\n  - {name: block, mass: 2.0, inertia: [1, 1, 1], position: [0, 0, 0], velocity: [0, 0, -1.0],\n"
      "     markers: [{name: c, point: [0, 0, 0]}]}\n"
      "joints:\n  - {name: rail, type: translational, i: ground.O, j: block.c}\n"
      "forces:\n  - {name: stop, type: joint_stop, motion: translation, i: ground.O, j: block.c, lower: -0.05,\n"
      "     stiffness: " + std::to_string(k) + ", damping: " + std::to_string(c) + "}\n");
  LoadedModel lm;
  std::unique_ptr<Watch> owner;
  Watch* w = nullptr;
  const RunResult r = runModel(path, GetParam(), 0.3, w, "block.vz", 0.0, owner, lm);
  ASSERT_TRUE(r.completed) << r.message;
  // Rebound speed: the final velocity (the block leaves the stop and coasts).
  const std::vector<double>& last = w->row;
  const double vOut = last[static_cast<std::size_t>(w->set.find("block.vz"))];
  EXPECT_NEAR(vOut / v0 / restitution(k, c, m), 1.0, 0.01);
  EXPECT_EQ(eventsNamed(r, "stop#0"), 2);
  EXPECT_NEAR(last[static_cast<std::size_t>(w->set.find("stop.force"))], 0.0, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Integrators, JointStopRestitution, ::testing::Values("pece", "ida"),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });
