// Joint-space channels (issue 19): a compound pendulum on a revolute reports its hinge angle,
// rate and acceleration, and the acceleration is the closed form -(m g l / J) sin(theta) at
// every output; a block on a translational joint and a spring reports travel, rate and
// acceleration -k x / m; the channels have their units.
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

std::string writeModel(const std::string& name, const std::string& text) { return test::writeTestModel("joint_channels", name, text); }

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
  std::string unit(const std::string& channel) const {
    const int k = set.find(channel);
    return k < 0 ? "" : set.channels()[static_cast<std::size_t>(k)].unit;
  }
  ChannelSet set;
  std::vector<std::vector<double>> rows;
};

void runModel(const Model& m, double tEnd, Rows& rows) {
  IntegratorOptions o;
  o.rtol = o.atol = 1e-10;
  DynamicSystem sys(m, LinearAlgebra::Sparse);
  State s = m.initialState();
  ASSERT_TRUE(makeIntegrator("pece", o)->run(sys, s, tEnd, 0.01, &rows, {}).completed);
}

}  // namespace

// The arm (m = 1 kg, CoM l = 1 m from the hinge, J = Iyy + m l^2 = 1.1) about the y axis,
// released from 60 degrees.
TEST(JointChannels, ACompoundPendulumReportsItsHingeAngleRateAndAcceleration) {
  const double m = 1.0, l = 1.0, J = 1.1, theta0 = M_PI / 3;
  const std::string path = writeModel("pendulum",
      "odyn: 1\nname: pendulum\ngravity: [0, 0, -9.80665]\n"
      "ground:\n  markers: [{name: P, point: [0, 0, 0], z_axis: [0, -1, 0], x_axis: [0, 0, -1]}]\n"
      "bodies:\n  - {name: arm, mass: 1.0, inertia: [0.1, 0.1, 0.1], position: [" + std::to_string(std::sin(theta0)) +
      ", 0, " + std::to_string(-std::cos(theta0)) + "],\n"
      "     orientation: {axis: [0, -1, 0], angle: " + std::to_string(theta0) + "},\n"
      "     markers: [{name: pivot, point: [0, 0, 1], z_axis: [0, -1, 0], x_axis: [0, 0, -1]}]}\n"
      "joints:\n  - {name: hinge, type: revolute, i: ground.P, j: arm.pivot}\n");
  LoadedModel lm = loadModelFile(path);
  Rows rows(*lm.model);
  runModel(*lm.model, 2.0, rows);
  EXPECT_EQ(rows.unit("hinge.angle"), "rad");
  EXPECT_EQ(rows.unit("hinge.angle_rate"), "rad/s");
  EXPECT_EQ(rows.unit("hinge.angle_acceleration"), "rad/s^2");
  EXPECT_EQ(rows.unit("arm.pitch"), "rad");
  EXPECT_EQ(rows.unit("arm.alphay_body"), "rad/s^2");
  EXPECT_NEAR(rows.at(0, "hinge.angle"), theta0, 1e-6);  // the file's data rounded to 1e-6
  double swing = 0;
  for (std::size_t r = 0; r < rows.rows.size(); ++r) {
    const double th = rows.at(r, "hinge.angle");
    // The angle is the arm's: its CoM at (l sin th, 0, -l cos th).
    EXPECT_NEAR(rows.at(r, "arm.x"), l * std::sin(th), 1e-8);
    EXPECT_NEAR(rows.at(r, "arm.z"), -l * std::cos(th), 1e-8);
    // The rate is the arm's angular velocity about -y (body frame = about the pivot's axis).
    EXPECT_NEAR(rows.at(r, "hinge.angle_rate"), -rows.at(r, "arm.wy_body"), 1e-8);
    EXPECT_NEAR(rows.at(r, "hinge.angle_acceleration"), -(m * g0 * l / J) * std::sin(th), 1e-7);
    // The body's own channels see the same motion: a turn by -th about y is pitch -th (no
    // roll, no yaw), and its angular acceleration about y is minus the hinge's.
    EXPECT_NEAR(rows.at(r, "arm.pitch"), -th, 1e-8);
    EXPECT_NEAR(rows.at(r, "arm.roll"), 0.0, 1e-8);
    EXPECT_NEAR(rows.at(r, "arm.yaw"), 0.0, 1e-8);
    EXPECT_NEAR(rows.at(r, "arm.alphay_body"), -rows.at(r, "hinge.angle_acceleration"), 1e-7);
    EXPECT_NEAR(rows.at(r, "arm.alphax_body"), 0.0, 1e-8);
    swing = std::max(swing, std::abs(th - theta0));
  }
  EXPECT_GT(swing, 1.5);  // it swings through the bottom
}

// A 2 kg block on a rail along x, on a spring k = 50 N/m from its rest at x = 0.3.
TEST(JointChannels, ABlockOnARailReportsItsTravel) {
  const double mass = 2.0, k = 50.0, x0 = 0.1;
  const std::string path = writeModel("rail",
      "odyn: 1\nname: rail\n"
      "ground:\n  markers: [{name: O, point: [0, 0, 0], z_axis: [1, 0, 0], x_axis: [0, 1, 0]},\n"
      "                    {name: anchor, point: [-1, 0, 0]}]\n"
      "bodies:\n  - {name: block, mass: 2.0, inertia: [1, 1, 1], position: [0.1, 0, 0],\n"
      "     markers: [{name: c, point: [0, 0, 0], z_axis: [1, 0, 0], x_axis: [0, 1, 0]}]}\n"
      "joints:\n  - {name: rail, type: translational, i: ground.O, j: block.c}\n"
      "forces:\n  - {name: spring, type: spring_damper, i: ground.anchor, j: block.c, stiffness: 50, free_length: 1.0}\n");
  LoadedModel lm = loadModelFile(path);
  Rows rows(*lm.model);
  runModel(*lm.model, 1.0, rows);
  EXPECT_EQ(rows.unit("rail.travel"), "m");
  const double w = std::sqrt(k / mass);
  for (std::size_t r = 0; r < rows.rows.size(); ++r) {
    const double t = rows.at(r, "time");
    EXPECT_NEAR(rows.at(r, "rail.travel"), x0 * std::cos(w * t), 1e-7);
    EXPECT_NEAR(rows.at(r, "rail.travel_rate"), -x0 * w * std::sin(w * t), 1e-6);
    EXPECT_NEAR(rows.at(r, "rail.travel_acceleration"), -(k / mass) * rows.at(r, "rail.travel"), 1e-8);
  }
}

// A crank driven at theta_d(t) = 0.5 t + 0.2 t^2 reports the imposed angle and rate beside the
// measured joint angle, which follows it.
TEST(JointChannels, ADriverReportsItsTargetBesideTheMeasuredAngle) {
  const std::string path = writeModel("driven",
      "odyn: 1\nname: driven\ngravity: [0, 0, -9.80665]\n"
      "ground:\n  markers: [{name: P, point: [0, 0, 0]}]\n"
      "bodies:\n  - {name: crank, mass: 1.0, inertia: [0.1, 0.1, 0.1], position: [0.5, 0, 0],\n"
      "     markers: [{name: pivot, point: [-0.5, 0, 0]}]}\n"
      "joints:\n  - {name: hinge, type: revolute, i: ground.P, j: crank.pivot}\n"
      "drivers:\n  - {name: motor, type: rotation, i: ground.P, j: crank.pivot,\n"
      "     function: {polynomial: [0, 0.5, 0.2]}}\n");
  LoadedModel lm = loadModelFile(path);
  DynamicSystem sys(*lm.model, LinearAlgebra::Sparse);
  Rows rows(*lm.model);
  EXPECT_EQ(rows.unit("motor.target"), "rad");
  EXPECT_EQ(rows.unit("motor.target_rate"), "rad/s");
  State s = lm.model->initialState();
  for (double t : {0.0, 0.7, 1.5}) {
    s.t = t;
    const double target = 0.5 * t + 0.2 * t * t;
    s.q.segment<3>(0) = Vec3(0.5 * std::cos(target), 0.5 * std::sin(target), 0);
    s.q.segment<4>(3) = Quat(std::cos(target / 2), 0, 0, std::sin(target / 2));
    s.v.segment<3>(0) = (0.5 + 0.4 * t) * Vec3(-0.5 * std::sin(target), 0.5 * std::cos(target), 0);
    s.v.segment<3>(3) = Vec3(0, 0, 0.5 + 0.4 * t);
    rows.output(s, sys);
    EXPECT_NEAR(rows.rows.back()[static_cast<std::size_t>(rows.set.find("motor.target"))], target, 1e-14);
    EXPECT_NEAR(rows.rows.back()[static_cast<std::size_t>(rows.set.find("motor.target_rate"))], 0.5 + 0.4 * t, 1e-14);
    EXPECT_NEAR(rows.rows.back()[static_cast<std::size_t>(rows.set.find("hinge.angle"))], target, 1e-12);
    EXPECT_NEAR(rows.rows.back()[static_cast<std::size_t>(rows.set.find("crank.yaw"))], target, 1e-12);
  }
}

// A table's interpolation is the model file's choice: the same points read as a linear and
// as a monotone table give the secant and a value without overshoot at the same time.
TEST(JointChannels, ATableDriverUsesTheInterpolationItNames) {
  for (const std::string how : {"linear", "monotone", "spline"}) {
    const std::string path = writeModel("table_" + how,
        "odyn: 1\nname: table\n"
        "ground:\n  markers: [{name: P, point: [0, 0, 0]}]\n"
        "bodies:\n  - {name: crank, mass: 1.0, inertia: [0.1, 0.1, 0.1], position: [0.5, 0, 0],\n"
        "     markers: [{name: pivot, point: [-0.5, 0, 0]}]}\n"
        "joints:\n  - {name: hinge, type: revolute, i: ground.P, j: crank.pivot}\n"
        "drivers:\n  - {name: motor, type: rotation, i: ground.P, j: crank.pivot,\n"
        "     function: {table: {t: [0, 1, 1.2, 3], value: [0, 0, 1, 1], interpolation: " + how + "}}}\n");
    LoadedModel lm = loadModelFile(path);
    DynamicSystem sys(*lm.model, LinearAlgebra::Sparse);
    Rows rows(*lm.model);
    State s = lm.model->initialState();
    s.t = 1.1;
    rows.output(s, sys);
    s.t = 2.0;
    rows.output(s, sys);
    const double mid = rows.at(0, "motor.target"), flat = rows.at(1, "motor.target");
    if (how == "linear") {
      EXPECT_NEAR(mid, 0.5, 1e-14);
    }
    if (how == "spline") {
      EXPECT_GT(std::abs(flat - 1.0), 1e-3) << "the natural spline was expected to overshoot";
    } else {
      EXPECT_NEAR(flat, 1.0, 1e-15) << how;
    }
  }
}
