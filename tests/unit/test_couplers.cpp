// Couplers and the screw joint (issue 19): the coupler's equation against finite differences
// among four bodies; a gear pair of non-integer ratio whose driving shaft swings over the top
// many times conserves energy to 1e-9 and holds its ratio to 1e-10 over every turn; a rack
// and pinion holds travel = radius * angle; a nut falling on a vertical screw descends with
// the closed-form acceleration m g / (m + J (2 pi / p)^2) through several turns; both
// integrators.
#include <gtest/gtest.h>

#include "TestFiles.h"

#include <cmath>
#include <fstream>
#include <random>

#include "TestSupport.h"
#include "odyn/integrators/Scenario.h"
#include "odyn/io/ModelFile.h"
#include "odyn/multibody/constraints/Couplers.h"
#include "odyn/multibody/constraints/Joints.h"
#include "odyn/system/Channels.h"
#include "odyn/system/Evaluation.h"
#include "odyn/system/KinematicAnalysis.h"

using namespace odyn;

namespace {

constexpr double g0 = 9.80665;

std::string writeModel(const std::string& name, const std::string& text) { return test::writeTestModel("coupler", name, text); }

// The channels at every output, and the energy (kinetic + potential) of each state.
struct Record final : OutputSink {
  explicit Record(const Model& m) : set(m), ws(m) {}
  void output(const State& s, DynamicSystem& sys) override {
    std::vector<double> row;
    set.evaluate(s, sys, row);
    rows.push_back(row);
    updateKinematics(sys.model(), s.q, s.v, ws);
    energy.push_back(kineticEnergy(sys.model(), s.v) + potentialEnergy(sys.model(), ws, s.t));
  }
  std::vector<double> column(const std::string& channel) const {
    const int k = set.find(channel);
    EXPECT_GE(k, 0) << channel;
    std::vector<double> out;
    for (const auto& r : rows) out.push_back(k < 0 ? NAN : r[static_cast<std::size_t>(k)]);
    return out;
  }
  ChannelSet set;
  Workspace ws;
  std::vector<std::vector<double>> rows;
  std::vector<double> energy;
};

// An angle channel made continuous (outputs close enough that it turns < pi between them).
std::vector<double> unwrap(std::vector<double> a) {
  for (std::size_t k = 1; k < a.size(); ++k) a[k] = a[k - 1] + std::remainder(a[k] - a[k - 1], 2 * M_PI);
  return a;
}

RunResult run(const Model& m, const std::string& integrator, double tEnd, double dt, double tol, OutputSink* sink) {
  IntegratorOptions o;
  o.rtol = o.atol = tol;
  DynamicSystem sys(m, LinearAlgebra::Sparse);
  State s = m.initialState();
  return makeIntegrator(integrator, o)->run(sys, s, tEnd, dt, sink, {});
}

}  // namespace

// A revolute (bodies one, two) coupled to a translational joint (three, four): the coupler's
// Phi_q and gamma against central differences, as the joints' are checked.
TEST(Coupler, JacobianAmongFourBodiesMatchesFiniteDifferences) {
  int checked = 0;
  for (unsigned seed = 0; seed < 8; ++seed) {
    std::mt19937 rng(700 + seed);
    Model m;
    for (const char* n : {"one", "two", "three", "four"}) {
      BodyProperties p;
      p.position = test::randomVec(rng);
      p.orientation = test::randomQuat(rng);
      m.addBody(n, p).addMarker("m", test::randomVec(rng, 0.5), test::randomFrame(rng));
    }
    m.add<RevoluteJoint>("hinge", MarkerRef{"one", "m"}, MarkerRef{"two", "m"});
    m.add<TranslationalJoint>("slide", MarkerRef{"three", "m"}, MarkerRef{"four", "m"});
    m.add<JointCoupler>("couple", "hinge", "slide", 0.37, 0.1);
    m.finalize();
    Workspace ws(m);
    const Vec q = m.initialCoordinates();
    Vec v(m.numVelocities());
    for (int k = 0; k < v.size(); ++k) v[k] = std::uniform_real_distribution<double>(-1.5, 1.5)(rng);
    auto phi = [&](const Vec& dx) {
      Vec qq = q;
      incrementCoordinates(m, qq, dx);
      updateKinematics(m, qq, Vec::Zero(m.numVelocities()), ws);
      evaluateConstraints(m, 0.0, ws);
      return Vec(ws.phi);
    };
    updateKinematics(m, q, v, ws);
    evaluateConstraints(m, 0.0, ws);
    ASSERT_EQ(m.constraints()[2]->numBodies(), 4);
    const int row = m.rowOffset(2);
    const Mat J = denseConstraintJacobian(m, ws, false);
    const double gamma = ws.gamma[row];
    const double h = 1e-6, hs = 1e-4;
    Vec fd(m.numVelocities());
    const Vec zero = Vec::Zero(m.numVelocities());
    for (int k = 0; k < m.numVelocities(); ++k) {
      Vec dx = zero;
      dx[k] = h;
      fd[k] = (phi(dx)[row] - phi(-dx)[row]) / (2 * h);
    }
    EXPECT_LT(test::relErr(Mat(J.row(row)), Mat(fd.transpose())), 1e-6);
    const double second = (phi(v * hs)[row] - 2 * phi(zero)[row] + phi(-v * hs)[row]) / (hs * hs);
    EXPECT_NEAR(gamma, -second, 1e-5 * std::max(1.0, std::abs(second)));
    ++checked;
  }
  EXPECT_EQ(checked, 8);
}

class Couplers : public ::testing::TestWithParam<std::string> {};

// Shaft a (2 kg, CoM 0.2 m off its axis, J_a = 0.1 + 2 * 0.2^2 about the hinge) drives shaft
// b (J_b = 0.02) through gears of ratio -2.5, under gravity across the axes. Spun at 8 rad/s
// it goes over the top (its kinetic energy exceeds the 7.85 J of the climb): about four turns
// of a and ten of b in 3 s.
TEST_P(Couplers, AGearPairConservesEnergyAndHoldsItsRatioOverManyTurns) {
  const double r = -2.5;
  const std::string path = writeModel("gear",
      "odyn: 1\nname: gear\ngravity: [0, -9.80665, 0]\n"
      "ground:\n  markers: [{name: A, point: [0, 0, 0]}, {name: B, point: [1, 0, 0]}]\n"
      "bodies:\n"
      "  - {name: a, mass: 2.0, inertia: [0.05, 0.05, 0.1], position: [0.2, 0, 0], velocity: [0, 1.6, 0],\n"
      "     angular_velocity: [0, 0, 8], markers: [{name: hub, point: [-0.2, 0, 0]}]}\n"
      "  - {name: b, mass: 1.0, inertia: [0.01, 0.01, 0.02], position: [1, 0, 0], angular_velocity: [0, 0, -20],\n"
      "     markers: [{name: hub, point: [0, 0, 0]}]}\n"
      "joints:\n"
      "  - {name: hinge_a, type: revolute, i: ground.A, j: a.hub}\n"
      "  - {name: hinge_b, type: revolute, i: ground.B, j: b.hub}\n"
      "  - {name: mesh, type: coupler, joint1: hinge_a, joint2: hinge_b, ratio: -2.5}\n");
  LoadedModel lm = loadModelFile(path);
  Record rec(*lm.model);
  const RunResult res = run(*lm.model, GetParam(), 3.0, 0.002, 1e-12, &rec);
  ASSERT_TRUE(res.completed) << res.message;
  const std::vector<double> a = unwrap(rec.column("hinge_a.angle")), b = unwrap(rec.column("hinge_b.angle"));
  double ratioError = 0, energyError = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ratioError = std::max(ratioError, std::abs(b[k] - r * a[k]));
    energyError = std::max(energyError, std::abs(rec.energy[k] - rec.energy[0]));
  }
  EXPECT_GT(a.back() - a.front(), 6 * M_PI);  // more than three turns of a (so 7.5 of b)
  EXPECT_LT(ratioError, 1e-10);
  EXPECT_LT(energyError, 1e-9 * std::abs(rec.energy[0]) + 1e-9);
  int windowEvents = 0;
  for (const EventRecord& e : res.events) windowEvents += e.name == "mesh#0";
  EXPECT_GE(windowEvents, 6);  // the revolution window followed a: one event per half turn
  std::printf("%s gear: ratio error %.2e, energy error %.2e J of %.3f J, %d window events, %ld steps\n",
              GetParam().c_str(), ratioError, energyError, rec.energy[0], windowEvents, res.stats.steps);
}

// A pinion (J = 0.01, radius 0.05 m) on a revolute drives a 3 kg rack on a translational
// joint along x held by a spring (k = 400 N/m): travel = 0.05 * angle throughout, and the
// energy is conserved. Closed form: omega^2 = k rho^2 / (J + m rho^2) in the angle.
TEST_P(Couplers, ARackAndPinionOscillatesAsItsClosedForm) {
  const double J = 0.01, rho = 0.05, m = 3.0, k = 400.0, s0 = 0.02;
  const std::string path = writeModel("rack",
      "odyn: 1\nname: rack\n"
      "ground:\n  markers: [{name: P, point: [0, 0, 0]}, {name: R, point: [0, -0.05, 0], z_axis: [1, 0, 0], x_axis: [0, 1, 0]},\n"
      "                    {name: anchor, point: [-1, -0.05, 0]}]\n"
      "bodies:\n"
      "  - {name: pinion, mass: 0.5, inertia: [0.005, 0.005, 0.01], markers: [{name: hub, point: [0, 0, 0]}]}\n"
      "  - {name: rack, mass: 3.0, inertia: [0.1, 0.1, 0.1], position: [0.02, -0.05, 0],\n"
      "     markers: [{name: c, point: [0, 0, 0], z_axis: [1, 0, 0], x_axis: [0, 1, 0]}]}\n"
      "joints:\n"
      "  - {name: pinion_hinge, type: revolute, i: ground.P, j: pinion.hub}\n"
      "  - {name: rack_slide, type: translational, i: ground.R, j: rack.c}\n"
      "  - {name: mesh, type: coupler, joint1: pinion_hinge, joint2: rack_slide, ratio: 0.05, offset: 0.02}\n"
      "forces:\n  - {name: spring, type: spring_damper, i: ground.anchor, j: rack.c, stiffness: 400, free_length: 1.0}\n");
  LoadedModel lm = loadModelFile(path);
  Record rec(*lm.model);
  ASSERT_TRUE(run(*lm.model, GetParam(), 1.0, 0.005, 1e-12, &rec).completed);
  const std::vector<double> th = unwrap(rec.column("pinion_hinge.angle")), s = rec.column("rack_slide.travel"),
                            t = rec.column("time");
  // The rack starts at s0 (offset) at rest: s(t) = s0 cos(w t), with the pinion's inertia
  // reflected as J / rho^2 on the rack.
  const double w = std::sqrt(k / (m + J / (rho * rho)));
  double coupling = 0, closed = 0, energy = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    coupling = std::max(coupling, std::abs(s[i] - (rho * th[i] + s0)));
    closed = std::max(closed, std::abs(s[i] - s0 * std::cos(w * t[i])));
    energy = std::max(energy, std::abs(rec.energy[i] - rec.energy[0]));
  }
  EXPECT_LT(coupling, 1e-10);
  EXPECT_LT(closed, 1e-8);
  EXPECT_LT(energy, 1e-9);
}

// A nut (m = 0.4 kg, J = 2e-5 about the axis) released on a vertical screw of pitch 0.01 m:
// z'' = -m g / (m + J (2 pi / p)^2), and its angle is 2 pi z / p over every turn.
TEST_P(Couplers, ANutOnAScrewFallsWithTheClosedFormAcceleration) {
  const double m = 0.4, J = 2e-5, p = 0.01;
  const std::string path = writeModel("screw",
      "odyn: 1\nname: screw\ngravity: [0, 0, -9.80665]\n"
      "ground:\n  markers: [{name: axis, point: [0, 0, 0]}]\n"
      "bodies:\n  - {name: nut, mass: 0.4, inertia: [1.0e-5, 1.0e-5, 2.0e-5], markers: [{name: c, point: [0, 0, 0]}]}\n"
      "joints:\n  - {name: thread, type: screw, i: ground.axis, j: nut.c, pitch: 0.01}\n");
  LoadedModel lm = loadModelFile(path);
  Record rec(*lm.model);
  ASSERT_TRUE(run(*lm.model, GetParam(), 0.5, 0.001, 1e-12, &rec).completed);
  const double a = -m * g0 / (m + J * std::pow(2 * M_PI / p, 2));
  const std::vector<double> z = rec.column("nut.z"), t = rec.column("time"), th = unwrap(rec.column("thread.angle"));
  double fall = 0, lead = 0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    fall = std::max(fall, std::abs(z[i] - 0.5 * a * t[i] * t[i]));
    lead = std::max(lead, std::abs(th[i] - 2 * M_PI * z[i] / p));
  }
  EXPECT_LT(th.back(), -10 * M_PI);  // five turns and more
  EXPECT_LT(fall, 1e-9);
  EXPECT_LT(lead, 1e-8);
}

INSTANTIATE_TEST_SUITE_P(BothIntegrators, Couplers, ::testing::Values("pece", "ida"));

// A URDF mimic joint (j2 = 0.5 j1 + 0.1) becomes a coupler: the two-link arm swings under
// gravity with its second hinge following the first.
TEST(Couplers, AUrdfMimicJointFollowsTheJointItMimics) {
  const std::string dir = testing::TempDir();
  std::ofstream(dir + "odyn_coupler_mimic.urdf") <<
      "<?xml version=\"1.0\"?>\n<robot name=\"mimic\">\n  <link name=\"base\"/>\n"
      "  <link name=\"link1\"><inertial><origin xyz=\"0.5 0 0\" rpy=\"0 0 0\"/><mass value=\"1.0\"/>\n"
      "    <inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.09\" iyz=\"0\" izz=\"0.09\"/></inertial></link>\n"
      "  <link name=\"link2\"><inertial><origin xyz=\"0.4 0 0\" rpy=\"0 0 0\"/><mass value=\"0.5\"/>\n"
      "    <inertia ixx=\"0.005\" ixy=\"0\" ixz=\"0\" iyy=\"0.03\" iyz=\"0\" izz=\"0.03\"/></inertial></link>\n"
      "  <joint name=\"j1\" type=\"continuous\"><parent link=\"base\"/><child link=\"link1\"/>\n"
      "    <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/><axis xyz=\"0 1 0\"/></joint>\n"
      "  <joint name=\"j2\" type=\"continuous\"><parent link=\"link1\"/><child link=\"link2\"/>\n"
      "    <origin xyz=\"1 0 0\" rpy=\"0 0 0\"/><axis xyz=\"0 1 0\"/><mimic joint=\"j1\" multiplier=\"0.5\" offset=\"0.1\"/></joint>\n"
      "</robot>\n";
  std::ofstream(dir + "odyn_coupler_mimic.yaml") << "odyn: 1\nname: mimic\ngravity: [0, 0, -9.81]\n"
      "urdf:\n  - {file: odyn_coupler_mimic.urdf, initial: {j1: 0.0, j2: 0.1}}\n";
  LoadedModel lm = loadModelFile(dir + "odyn_coupler_mimic.yaml");
  ASSERT_NE(lm.model->findElement("j2_mimic"), nullptr);
  Record rec(*lm.model);
  ASSERT_TRUE(run(*lm.model, "pece", 1.0, 0.01, 1e-11, &rec).completed);
  const std::vector<double> a = rec.column("j1.angle"), b = rec.column("j2.angle");
  double worst = 0, swing = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    worst = std::max(worst, std::abs(b[k] - (0.5 * a[k] + 0.1)));
    swing = std::max(swing, std::abs(a[k]));
  }
  EXPECT_GT(swing, 0.5);
  EXPECT_LT(worst, 1e-10);
}

// A nut placed 3.25 pitches up its screw starts 3.25 turns round (its revolution window is
// chosen from the travel), so the start keeps it where it is; a kinematic sweep that turns a
// driven gear through five turns keeps the coupled angle on the ratio (the windows follow
// the assembled poses).
TEST(Couplers, WindowsFollowThePoseOutsideTheIntegration) {
  {
    const std::string path = writeModel("screw_placed",
        "odyn: 1\nname: screw_placed\n"
        "ground:\n  markers: [{name: axis, point: [0, 0, 0]}]\n"
        "bodies:\n  - {name: nut, mass: 0.4, inertia: [1.0e-5, 1.0e-5, 2.0e-5], position: [0, 0, 0.0325],\n"
        "     orientation: {axis: [0, 0, 1], angle: 1.5707963267948966}, markers: [{name: c, point: [0, 0, 0]}]}\n"
        "joints:\n  - {name: thread, type: screw, i: ground.axis, j: nut.c, pitch: 0.01}\n");
    LoadedModel lm = loadModelFile(path);
    Workspace ws(*lm.model);
    State s = lm.model->initialState();
    const AssemblyResult r = assemblePositions(*lm.model, s, ws);
    EXPECT_LT(r.largestMove, 1e-12);  // already on the thread: 3.25 turns = 0.0325 m
    EXPECT_LT(r.largestTurn, 1e-12);
  }
  const std::string path = writeModel("gear_sweep",
      "odyn: 1\nname: gear_sweep\n"
      "ground:\n  markers: [{name: A, point: [0, 0, 0]}, {name: B, point: [1, 0, 0]}]\n"
      "bodies:\n  - {name: a, mass: 1, inertia: [1, 1, 1], markers: [{name: hub, point: [0, 0, 0]}]}\n"
      "  - {name: b, mass: 1, inertia: [1, 1, 1], position: [1, 0, 0], markers: [{name: hub, point: [0, 0, 0]}]}\n"
      "joints:\n  - {name: hinge_a, type: revolute, i: ground.A, j: a.hub}\n"
      "  - {name: hinge_b, type: revolute, i: ground.B, j: b.hub}\n"
      "  - {name: mesh, type: coupler, joint1: hinge_a, joint2: hinge_b, ratio: -0.4}\n"
      "drivers:\n  - {name: turn, type: rotation, i: ground.A, j: a.hub, function: {linear: [0, 1.0]}}\n");
  LoadedModel lm = loadModelFile(path);
  Workspace ws(*lm.model);
  State s = lm.model->initialState();
  double worst = 0;
  for (int k = 0; k <= 320; ++k) {  // 32 rad of a: five turns, in steps of 0.1 rad
    s.t = 0.1 * k;
    assemblePositions(*lm.model, s, ws);
    const double b = std::atan2(ws.kin[2].A(1, 0), ws.kin[2].A(0, 0));  // body b's turn about z
    worst = std::max(worst, std::abs(std::remainder(b - (-0.4 * s.t), 2 * M_PI)));
  }
  EXPECT_LT(worst, 1e-9);
}
