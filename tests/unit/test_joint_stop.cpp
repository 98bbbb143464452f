// Joint stops (issue 19): a pendulum released from the horizontal onto a revolute stop at its
// lowest point, and a block sliding into a translational stop, rebound with the coefficient
// of restitution of the linear spring-damper contact, exp(-pi zeta / sqrt(1 - zeta^2)); the
// contact and the release are events of the run. Both integrators.
#include <gtest/gtest.h>

#include "TestFiles.h"

#include <cmath>
#include <fstream>

#include "odyn/integrators/Scenario.h"
#include "odyn/io/ModelFile.h"
#include "odyn/system/Channels.h"

using namespace odyn;

namespace {

constexpr double g0 = 9.80665;

std::string writeModel(const std::string& name, const std::string& text) { return test::writeTestModel("stop", name, text); }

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

namespace {

// Records the links' positions and velocities at every output.
struct Trace final : OutputSink {
  explicit Trace(const Model& m) : set(m) {
    for (const char* c : {"link1.x", "link1.z", "link2.x", "link2.z", "link1.vx", "link2.vz"}) columns.push_back(set.find(c));
  }
  void output(const State& s, DynamicSystem& sys) override {
    set.evaluate(s, sys, row);
    for (int k : columns) values.push_back(row[static_cast<std::size_t>(k)]);
  }
  ChannelSet set;
  std::vector<int> columns;
  std::vector<double> row, values;
};

// The trace of a 1 s run, and the number of switching-function events in it.
std::vector<double> trace(const std::string& path, int& stopEvents) {
  LoadedModel lm = loadModelFile(path);
  Trace t(*lm.model);
  IntegratorOptions o;
  o.rtol = o.atol = 1e-11;
  DynamicSystem sys(*lm.model, LinearAlgebra::Sparse);
  State s = lm.model->initialState();
  const RunResult r = makeIntegrator("pece", o)->run(sys, s, 1.0, 0.01, &t, {});
  EXPECT_TRUE(r.completed) << r.message;
  stopEvents = 0;
  // The stops' events (the URDF's velocity limits are watched too: "_rate_limit#" events).
  for (const EventRecord& e : r.events)
    stopEvents += e.name.find("_limit#") != std::string::npos && e.name.find("_rate_limit#") == std::string::npos;
  return t.values;
}

}  // namespace

// A two-link arm (hinges about y, limits as stops) as a URDF with initial joint positions,
// and the same arm written out in YAML at the posed configuration with joint_stop elements:
// the same motion to 1e-9 while the first joint runs into its upper limit.
namespace {
void writeArmUrdf(const std::string& dir) {
  std::ofstream(dir + "odyn_stop_arm2.urdf") <<
      "<?xml version=\"1.0\"?>\n<robot name=\"arm2\">\n  <link name=\"base\"/>\n"
      "  <link name=\"link1\"><inertial><origin xyz=\"0.5 0 0\" rpy=\"0 0 0\"/><mass value=\"1.0\"/>\n"
      "    <inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.09\" iyz=\"0\" izz=\"0.09\"/></inertial></link>\n"
      "  <link name=\"link2\"><inertial><origin xyz=\"0.4 0 0\" rpy=\"0 0 0\"/><mass value=\"0.5\"/>\n"
      "    <inertia ixx=\"0.005\" ixy=\"0\" ixz=\"0\" iyy=\"0.03\" iyz=\"0\" izz=\"0.03\"/></inertial></link>\n"
      "  <joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"link1\"/>\n"
      "    <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1.0\" upper=\"0.8\" effort=\"10\" velocity=\"5\"/></joint>\n"
      "  <joint name=\"j2\" type=\"revolute\"><parent link=\"link1\"/><child link=\"link2\"/>\n"
      "    <origin xyz=\"1 0 0\" rpy=\"0 0 0\"/><axis xyz=\"0 1 0\"/><limit lower=\"-0.6\" upper=\"0.6\" effort=\"10\" velocity=\"5\"/></joint>\n"
      "</robot>\n";
}
}  // namespace

TEST(UrdfAsWritten, InitialPositionsAndLimitsMatchTheArmWrittenInYaml) {
  const std::string dir = testing::TempDir();
  writeArmUrdf(dir);
  const std::string stops = "stiffness: 500, damping: 5";
  std::ofstream(dir + "odyn_stop_arm2_urdf.yaml") << "odyn: 1\nname: arm2_urdf\ngravity: [0, 0, -9.81]\n"
      "urdf:\n  - {file: odyn_stop_arm2.urdf, limits: {" + stops + "}, initial: {j1: 0.3, j2: -0.5}}\n";
  // The posed arm: link 1 turned by 0.3 about y, link 2 by 0.3 - 0.5; R_y(a) x = (cos a, 0, -sin a).
  auto at = [](double a, double r, const Vec3& from) -> Vec3 { return from + r * Vec3(std::cos(a), 0, -std::sin(a)); };
  auto v3 = [](const Vec3& v) {
    char b[96];
    std::snprintf(b, sizeof b, "[%.17g, %.17g, %.17g]", v.x(), v.y(), v.z());
    return std::string(b);
  };
  const Vec3 o(0, 0, 0), c1 = at(0.3, 0.5, o), j2 = at(0.3, 1.0, o), c2 = at(-0.2, 0.4, j2);
  const Vec3 x1(std::cos(0.3), 0, -std::sin(0.3)), x2(std::cos(-0.2), 0, -std::sin(-0.2));
  std::ofstream(dir + "odyn_stop_arm2_yaml.yaml") << "odyn: 1\nname: arm2_yaml\ngravity: [0, 0, -9.81]\n"
      "ground:\n  markers: [{name: P, point: [0, 0, 0], z_axis: [0, 1, 0], x_axis: [1, 0, 0]}]\n"
      "bodies:\n"
      "  - {name: link1, mass: 1.0, inertia: [0.01, 0.09, 0.09], position: " + v3(c1) +
      ", orientation: {axis: [0, 1, 0], angle: 0.3},\n"
      "     markers: [{name: a, point_global: [0, 0, 0], z_axis: [0, 1, 0], x_axis: " + v3(x1) + "},\n"
      "               {name: b, point_global: " + v3(j2) + ", z_axis: [0, 1, 0], x_axis: " + v3(x1) + "}]}\n"
      "  - {name: link2, mass: 0.5, inertia: [0.005, 0.03, 0.03], position: " + v3(c2) +
      ", orientation: {axis: [0, 1, 0], angle: -0.2},\n"
      "     markers: [{name: a, point_global: " + v3(j2) + ", z_axis: [0, 1, 0], x_axis: " + v3(x2) + "}]}\n"
      "joints:\n  - {name: j1, type: revolute, i: ground.P, j: link1.a}\n"
      "  - {name: j2, type: revolute, i: link1.b, j: link2.a}\n"
      "forces:\n  - {name: j1_limit, type: joint_stop, i: ground.P, j: link1.a, lower: -1.0, upper: 0.8, " + stops + "}\n"
      "  - {name: j2_limit, type: joint_stop, i: link1.b, j: link2.a, lower: -0.6, upper: 0.6, " + stops + "}\n";
  int eventsUrdf = 0, eventsYaml = 0;
  const std::vector<double> a = trace(dir + "odyn_stop_arm2_urdf.yaml", eventsUrdf);
  const std::vector<double> b = trace(dir + "odyn_stop_arm2_yaml.yaml", eventsYaml);
  ASSERT_EQ(a.size(), b.size());
  double worst = 0;
  for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
  EXPECT_LT(worst, 1e-9);
  EXPECT_GE(eventsUrdf, 2) << "the arm reaches a limit";
  EXPECT_EQ(eventsUrdf, eventsYaml);
  // The initial pose as given: the URDF's link 2 starts where the YAML puts it.
  EXPECT_NEAR(a[2], c2.x(), 1e-12);
  EXPECT_NEAR(a[3], c2.z(), 1e-12);
  std::printf("URDF vs YAML arm: largest difference %.2e over 1 s, %d stop events\n", worst, eventsUrdf);
}

// Initial joint rates: the links start with the velocities the rates give them (link 1
// turning at w1 about y through the origin, link 2 at w1 + w2 about y through joint 2), the
// state is consistent as built (no projection needed), and the joint channels read the rates.
TEST(UrdfAsWritten, InitialJointRatesGiveTheLinksTheirVelocities) {
  const std::string dir = testing::TempDir();
  writeArmUrdf(dir);
  const double w1 = 0.7, w2 = -1.1;
  std::ofstream(dir + "odyn_stop_arm2_rates.yaml") << "odyn: 1\nname: arm2_rates\ngravity: [0, 0, -9.81]\n"
      "urdf:\n  - {file: odyn_stop_arm2.urdf, limits: ignore, initial: {j1: 0.3, j2: -0.5}, "
      "initial_velocity: {j1: 0.7, j2: -1.1}}\n";
  LoadedModel lm = loadModelFile(dir + "odyn_stop_arm2_rates.yaml");
  const State s = lm.model->initialState();
  DynamicSystem sys(*lm.model, LinearAlgebra::Sparse);
  sys.selectIndependentRows(0.0, s.q);
  EXPECT_LT(sys.violations(0.0, s.q, s.v).second, 1e-12);  // consistent as built
  auto at = [](double a, double r, const Vec3& from) -> Vec3 { return from + r * Vec3(std::cos(a), 0, -std::sin(a)); };
  const Vec3 c1 = at(0.3, 0.5, Vec3::Zero()), j2 = at(0.3, 1.0, Vec3::Zero()), c2 = at(-0.2, 0.4, j2);
  const Vec3 W1 = w1 * Vec3::UnitY(), W2 = (w1 + w2) * Vec3::UnitY();
  const Body& l1 = *lm.model->findBody("link1");
  const Body& l2 = *lm.model->findBody("link2");
  EXPECT_LT((s.v.segment<3>(l1.velocityOffset()) - W1.cross(c1)).norm(), 1e-12);
  EXPECT_LT((s.v.segment<3>(l2.velocityOffset()) - (W1.cross(j2) + W2.cross(c2 - j2))).norm(), 1e-12);
  ChannelSet set(*lm.model);
  std::vector<double> row;
  set.evaluate(s, sys, row);
  EXPECT_NEAR(row[static_cast<std::size_t>(set.find("j1.angle_rate"))], w1, 1e-12);
  EXPECT_NEAR(row[static_cast<std::size_t>(set.find("j2.angle_rate"))], w2, 1e-12);
  EXPECT_NEAR(row[static_cast<std::size_t>(set.find("j1.angle"))], 0.3, 1e-12);
  EXPECT_NEAR(row[static_cast<std::size_t>(set.find("j2.angle"))], -0.5, 1e-12);
}
