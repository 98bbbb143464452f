// Joint friction and the other URDF joint data (issue 19): a block sliding on a rail and a
// disk spinning on a revolute, each with Coulomb friction F, decelerate at F/m (F/J) exactly
// while their rate is far above the smoothing rate, the energy falling by the friction's
// work; a URDF joint's <dynamics friction> becomes the element; a URDF velocity limit is
// watched (each crossing an event); one URDF mounted twice under two prefixes gives two arms
// that move as the arm alone.
#include <gtest/gtest.h>

#include "TestFiles.h"

#include <cmath>
#include <fstream>

#include "odyn/integrators/Scenario.h"
#include "odyn/io/ModelFile.h"
#include "odyn/system/Channels.h"

using namespace odyn;

namespace {

std::string writeModel(const std::string& name, const std::string& text) { return test::writeTestModel("friction", name, text); }

struct Rows final : OutputSink {
  explicit Rows(const Model& m) : set(m) {}
  void output(const State& s, DynamicSystem& sys) override {
    std::vector<double> row;
    set.evaluate(s, sys, row);
    rows.push_back(row);
  }
  double at(std::size_t r, const std::string& channel) const {
    const int k = set.find(channel);
    EXPECT_GE(k, 0) << channel;
    return k < 0 ? NAN : rows[r][static_cast<std::size_t>(k)];
  }
  ChannelSet set;
  std::vector<std::vector<double>> rows;
};

}  // namespace

class JointFrictionRuns : public ::testing::TestWithParam<std::string> {};

// 1.5 kg at 2 m/s against 3 N: x = v0 t - (F/m) t^2 / 2 until it nearly stops at 1 s.
TEST_P(JointFrictionRuns, ASlidingBlockDeceleratesAtFOverM) {
  const double m = 1.5, F = 3.0, v0 = 2.0;
  const std::string path = writeModel("block",
      "odyn: 1\nname: block\n"
      "ground:\n  markers: [{name: O, point: [0, 0, 0], z_axis: [1, 0, 0], x_axis: [0, 1, 0]}]\n"
      "bodies:\n  - {name: block, mass: 1.5, inertia: [1, 1, 1], velocity: [2, 0, 0],\n"
      "     markers: [{name: c, point: [0, 0, 0], z_axis: [1, 0, 0], x_axis: [0, 1, 0]}]}\n"
      "joints:\n  - {name: rail, type: translational, i: ground.O, j: block.c}\n"
      "forces:\n  - {name: rub, type: joint_friction, i: ground.O, j: block.c, motion: translation, friction: 3,\n"
      "     smoothing: 1.0e-3}\n");
  LoadedModel lm = loadModelFile(path);
  Rows rows(*lm.model);
  IntegratorOptions o;
  o.rtol = o.atol = 1e-11;
  DynamicSystem sys(*lm.model, LinearAlgebra::Sparse);
  State s = lm.model->initialState();
  ASSERT_TRUE(makeIntegrator(GetParam(), o)->run(sys, s, 0.8, 0.01, &rows, {}).completed);
  for (std::size_t r = 0; r < rows.rows.size(); ++r) {
    const double t = rows.at(r, "time");
    EXPECT_NEAR(rows.at(r, "block.x"), v0 * t - 0.5 * (F / m) * t * t, 1e-9);
    EXPECT_NEAR(rows.at(r, "rub.force"), -F, 1e-12);  // tanh(v / 1e-3) = 1 for v >= 0.4 m/s
    EXPECT_NEAR(rows.at(r, "rub.rate"), v0 - (F / m) * t, 1e-9);
  }
}

// A disk (J = 0.2) at 10 rad/s against 0.5 N m on a revolute, with a torsion spring: the
// energy falls by exactly the friction's work, F times the angle turned (while it turns one
// way), and it stays below the start.
TEST_P(JointFrictionRuns, ASpinningDiskLosesTheFrictionsWork) {
  const double J = 0.2, F = 0.5, w0 = 10.0;
  const std::string path = writeModel("disk",
      "odyn: 1\nname: disk\n"
      "ground:\n  markers: [{name: O, point: [0, 0, 0]}]\n"
      "bodies:\n  - {name: disk, mass: 1.0, inertia: [0.1, 0.1, 0.2], angular_velocity: [0, 0, 10],\n"
      "     markers: [{name: c, point: [0, 0, 0]}]}\n"
      "joints:\n  - {name: axle, type: revolute, i: ground.O, j: disk.c}\n"
      "forces:\n  - {name: rub, type: joint_friction, i: ground.O, j: disk.c, friction: 0.5, smoothing: 1.0e-3}\n");
  LoadedModel lm = loadModelFile(path);
  Rows rows(*lm.model);
  IntegratorOptions o;
  o.rtol = o.atol = 1e-11;
  DynamicSystem sys(*lm.model, LinearAlgebra::Sparse);
  State s = lm.model->initialState();
  ASSERT_TRUE(makeIntegrator(GetParam(), o)->run(sys, s, 3.0, 0.01, &rows, {}).completed);
  // Stops at t = J w0 / F = 4 s; by 3 s it has turned w0 t - (F/J) t^2 / 2.
  for (std::size_t r = 0; r < rows.rows.size(); ++r) {
    const double t = rows.at(r, "time"), w = w0 - (F / J) * t;
    // To 1e-9 of the initial rate and energy (10 rad/s, 10 J), integrated at rtol 1e-11.
    EXPECT_NEAR(rows.at(r, "axle.angle_rate"), w, 1e-9 * w0);
    const double turned = rows.at(r, "axle.angle") - std::remainder(w0 * t - 0.5 * (F / J) * t * t, 2 * M_PI);
    EXPECT_NEAR(std::remainder(turned, 2 * M_PI), 0.0, 1e-8);
    const double wn = rows.at(r, "axle.angle_rate");
    EXPECT_NEAR(0.5 * J * wn * wn, 0.5 * J * w0 * w0 - F * (w0 * t - 0.5 * (F / J) * t * t), 1e-9 * 0.5 * J * w0 * w0);
  }
}

INSTANTIATE_TEST_SUITE_P(BothIntegrators, JointFrictionRuns, ::testing::Values("pece", "ida"));

TEST(JointFriction, AUrdfJointsFrictionBecomesTheElement) {
  const std::string dir = testing::TempDir();
  std::ofstream(dir + "odyn_friction_arm.urdf") <<
      "<?xml version=\"1.0\"?>\n<robot name=\"arm\">\n  <link name=\"base\"/>\n"
      "  <link name=\"link1\"><inertial><origin xyz=\"0.5 0 0\" rpy=\"0 0 0\"/><mass value=\"1.0\"/>\n"
      "    <inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.09\" iyz=\"0\" izz=\"0.09\"/></inertial></link>\n"
      "  <joint name=\"j1\" type=\"continuous\"><parent link=\"base\"/><child link=\"link1\"/>\n"
      "    <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/><axis xyz=\"0 0 1\"/><dynamics damping=\"0.0\" friction=\"0.25\"/></joint>\n"
      "</robot>\n";
  std::ofstream(dir + "odyn_friction_arm.yaml") << "odyn: 1\nname: arm\n"
      "urdf:\n  - {file: odyn_friction_arm.urdf, initial_velocity: {j1: 5.0}}\n";
  LoadedModel lm = loadModelFile(dir + "odyn_friction_arm.yaml");
  const PObject* f = lm.model->findElement("j1_friction");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->kind(), "joint_friction");
  // J about the axis = 0.09 + 1 * 0.5^2 = 0.34: the rate falls at 0.25 / 0.34 rad/s^2.
  Rows rows(*lm.model);
  IntegratorOptions o;
  o.rtol = o.atol = 1e-11;
  DynamicSystem sys(*lm.model, LinearAlgebra::Sparse);
  State s = lm.model->initialState();
  ASSERT_TRUE(makeIntegrator("pece", o)->run(sys, s, 1.0, 0.1, &rows, {}).completed);
  EXPECT_NEAR(rows.at(rows.rows.size() - 1, "j1.angle_rate"), 5.0 - 0.25 / 0.34, 1e-8);
}

// A URDF velocity limit is watched, not enforced: a pendulum released from the horizontal
// passes 2 rad/s on its way down and back, and every crossing is an event at which the rate
// is the limit (the channel's ratio crosses 1 between the outputs around it).
TEST(JointRateLimit, AUrdfVelocityLimitMakesEachCrossingAnEvent) {
  const std::string dir = testing::TempDir();
  std::ofstream(dir + "odyn_rate_arm.urdf") <<
      "<?xml version=\"1.0\"?>\n<robot name=\"arm\">\n  <link name=\"base\"/>\n"
      "  <link name=\"link1\"><inertial><origin xyz=\"0.5 0 0\" rpy=\"0 0 0\"/><mass value=\"1.0\"/>\n"
      "    <inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.09\" iyz=\"0\" izz=\"0.09\"/></inertial></link>\n"
      "  <joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"link1\"/>\n"
      "    <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/><axis xyz=\"0 1 0\"/><limit lower=\"-3\" upper=\"3\" effort=\"10\" velocity=\"2\"/></joint>\n"
      "</robot>\n";
  std::ofstream(dir + "odyn_rate_arm.yaml") << "odyn: 1\nname: arm\ngravity: [0, 0, -9.81]\n"
      "urdf:\n  - {file: odyn_rate_arm.urdf, limits: ignore}\n";
  LoadedModel lm = loadModelFile(dir + "odyn_rate_arm.yaml");
  ASSERT_NE(lm.model->findElement("j1_rate_limit"), nullptr);
  Rows rows(*lm.model);
  IntegratorOptions o;
  o.rtol = o.atol = 1e-10;
  DynamicSystem sys(*lm.model, LinearAlgebra::Sparse);
  State s = lm.model->initialState();
  const RunResult r = makeIntegrator("pece", o)->run(sys, s, 1.5, 0.001, &rows, {});
  ASSERT_TRUE(r.completed) << r.message;
  int events = 0;
  for (const EventRecord& e : r.events) {
    if (e.name != "j1_rate_limit#0") continue;
    ++events;
    const std::size_t k = static_cast<std::size_t>(std::floor(e.t / 0.001));
    ASSERT_LT(k + 1, rows.rows.size());
    const double before = rows.at(k, "j1_rate_limit.rate_ratio") - 1, after = rows.at(k + 1, "j1_rate_limit.rate_ratio") - 1;
    EXPECT_LE(before * after, 1e-9) << "at t = " << e.t;
  }
  EXPECT_GE(events, 2);  // faster than 2 rad/s on the way down, and slower again on the way up
}

// One URDF mounted twice under two prefixes at two places: two independent arms, each moving
// as the arm mounted alone (the second shifted by its mounting offset).
TEST(UrdfTwice, TwoPrefixedCopiesMoveAsTheArmAlone) {
  const std::string urdf = std::string(ODYN_SOURCE_DIR) + "/models/arm6.urdf";
  const std::string dir = testing::TempDir();
  std::ofstream(dir + "odyn_urdf_once.yaml") << "odyn: 1\nname: once\ngravity: [0, 0, -9.81]\n"
      "urdf:\n  - {file: " + urdf + "}\n";
  std::ofstream(dir + "odyn_urdf_twice.yaml") << "odyn: 1\nname: twice\ngravity: [0, 0, -9.81]\n"
      "urdf:\n  - {file: " + urdf + ", prefix: left_}\n  - {file: " + urdf + ", prefix: right_, position: [2, 0, 0]}\n";
  LoadedModel once = loadModelFile(dir + "odyn_urdf_once.yaml"), twice = loadModelFile(dir + "odyn_urdf_twice.yaml");
  ASSERT_EQ(twice.model->numBodies(), 2 * once.model->numBodies());
  ASSERT_EQ(twice.model->constraints().size(), 2 * once.model->constraints().size());
  auto runTo = [](const Model& m, Rows& rows) {
    IntegratorOptions o;
    o.rtol = o.atol = 1e-11;
    DynamicSystem sys(m, LinearAlgebra::Sparse);
    State s = m.initialState();
    EXPECT_TRUE(makeIntegrator("pece", o)->run(sys, s, 0.5, 0.05, &rows, {}).completed);
  };
  Rows a(*once.model), b(*twice.model);
  runTo(*once.model, a);
  runTo(*twice.model, b);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  double worst = 0, travel = 0;
  for (std::size_t r = 0; r < a.rows.size(); ++r)
    for (const auto& body : once.model->bodies()) {
      if (body->isGround()) continue;
      const std::string n = body->name();
      for (const char* c : {".x", ".y", ".z"}) {
        const double shift = std::string(c) == ".x" ? 2.0 : 0.0;
        worst = std::max(worst, std::abs(b.at(r, "left_" + n + c) - a.at(r, n + c)));
        worst = std::max(worst, std::abs(b.at(r, "right_" + n + c) - shift - a.at(r, n + c)));
        travel = std::max(travel, std::abs(a.at(r, n + c) - a.at(0, n + c)));
      }
    }
  EXPECT_GT(travel, 0.05);  // the arm falls under gravity: the copies are compared in motion
  EXPECT_LT(worst, 1e-8);
}
