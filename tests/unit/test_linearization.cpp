// Linearization and modes (issue 15) against closed forms: a mass on a spring (undamped and
// damped, with an input force and an output channel), a compound pendulum, a double
// pendulum, the closed-loop four-bar at its static equilibrium against an independent 1-DOF
// derivation, and a second linearization equal bit for bit to the first.
#include <gtest/gtest.h>

#include "TestFiles.h"

#include <cmath>
#include <complex>
#include <cstring>
#include <fstream>
#include <iterator>

#include "odyn/core/Error.h"
#include "odyn/integrators/Scenario.h"
#include "odyn/io/ModelFile.h"
#include "odyn/linear/FrequencyResponse.h"
#include "odyn/linear/Linearize.h"
#include "odyn/linear/Modes.h"

using namespace odyn;

namespace {

constexpr double g0 = 9.80665;

std::string writeModel(const std::string& name, const std::string& text) { return test::writeTestModel("linear", name, text); }

// A block of mass m on a rail along z, on a spring k with damper c, pushed by an input force.
std::string oscillator(double m, double k, double c) {
  return writeModel("oscillator_" + std::to_string(c),
                    "odyn: 1\nname: oscillator\ngravity: [0, 0, -9.80665]\n"
                    "ground:\n  markers: [{name: O, point: [0, 0, 0]}]\n"
                    "bodies:\n  - {name: block, mass: " + std::to_string(m) + ", inertia: [1, 1, 1], position: [0, 0, 1.0],\n"
                    "     markers: [{name: c, point: [0, 0, 0]}]}\n"
                    "joints:\n  - {name: rail, type: translational, i: ground.O, j: block.c}\n"
                    "forces:\n  - {name: spring, type: spring_damper, i: ground.O, j: block.c, stiffness: " + std::to_string(k) +
                    ",\n     damping: " + std::to_string(c) + ", free_length: 1.2}\n"
                    "  - {name: push, type: point_force, marker: block.c, direction: [0, 0, 1],\n"
                    "     magnitude: {input: {name: force, initial: 0.0}}}\n");
}

// Compound pendulums hanging from revolutes about y: link 1 (2 kg, CoM 0.5 m below its pivot,
// Iyy 0.2, 1 m long) and, for the double pendulum, link 2 (1.5 kg, CoM 0.6 m below its pivot
// at link 1's end, Iyy 0.1).
std::string pendulum(bool twoLinks) {
  std::string text =
      "odyn: 1\nname: pendulum\ngravity: [0, 0, -9.80665]\n"
      "ground:\n  markers: [{name: P, point: [0, 0, 0], z_axis: [0, 1, 0], x_axis: [1, 0, 0]}]\n"
      "bodies:\n  - {name: link1, mass: 2.0, inertia: [0.2, 0.2, 0.05], position: [0, 0, -0.5],\n"
      "     markers: [{name: top, point: [0, 0, 0.5], z_axis: [0, 1, 0], x_axis: [1, 0, 0]},\n"
      "               {name: end, point: [0, 0, -0.5], z_axis: [0, 1, 0], x_axis: [1, 0, 0]}]}\n";
  if (twoLinks)
    text += "  - {name: link2, mass: 1.5, inertia: [0.1, 0.1, 0.03], position: [0, 0, -1.6],\n"
            "     markers: [{name: top, point: [0, 0, 0.6], z_axis: [0, 1, 0], x_axis: [1, 0, 0]}]}\n";
  text += "joints:\n  - {name: hinge1, type: revolute, i: ground.P, j: link1.top}\n";
  if (twoLinks) text += "  - {name: hinge2, type: revolute, i: link1.end, j: link2.top}\n";
  return writeModel(twoLinks ? "double_pendulum" : "pendulum", text);
}

std::vector<Mode> oscillatoryModes(const LinearModel& lin) {
  std::vector<Mode> out;
  for (const Mode& m : modalAnalysis(lin))
    if (m.oscillatory) out.push_back(m);
  return out;
}

}  // namespace

TEST(Linearization, AMassOnASpringHasItsNaturalFrequencyInputAndOutput) {
  const double m = 4.0, k = 400.0;
  LoadedModel lm = loadModelFile(oscillator(m, k, 0.0));
  State s = lm.model->initialState();
  prepareStart(*lm.model, s, StartOptions{true, 0.0});  // the static equilibrium
  LinearizationOptions o;
  o.outputs = {"block.z", "spring.tension"};
  const LinearModel lin = linearize(*lm.model, s, lm.inputs, o);
  ASSERT_EQ(lin.numStates(), 2);
  EXPECT_EQ(lin.mechanismDof, 1);
  const auto modes = oscillatoryModes(lin);
  ASSERT_EQ(modes.size(), 1u);
  EXPECT_NEAR(modes[0].naturalFrequencyHz / (std::sqrt(k / m) / (2 * M_PI)), 1.0, 1e-6);
  EXPECT_LT(std::abs(modes[0].dampingRatio), 1e-8);
  EXPECT_EQ(modes[0].participation.front().first, "block z");
  // B: the input force accelerates the block by 1/m; C: z is a state, the spring force -k z.
  ASSERT_EQ(lin.numInputs(), 1);
  ASSERT_EQ(lin.numOutputs(), 2);
  EXPECT_EQ(lin.stateNames[0], "block.z");
  EXPECT_NEAR(lin.B(1, 0), 1 / m, 1e-9);
  EXPECT_NEAR(lin.B(0, 0), 0.0, 1e-12);
  EXPECT_NEAR(lin.C(0, 0), 1.0, 1e-9);
  EXPECT_NEAR(std::abs(lin.C(1, 0)), k, 1e-6 * k);
  EXPECT_NEAR(lin.D(0, 0), 0.0, 1e-12);
  // The static gain of z to the force is 1/k; far above resonance the phase is -180 deg.
  const auto h = frequencyResponse(lin, 0, 0, {1e-3, 100.0});
  EXPECT_NEAR(std::abs(h[0]) * k, 1.0, 1e-6);
  EXPECT_NEAR(std::abs(std::arg(h[1])), M_PI, 1e-6);
}

TEST(Linearization, ADampedOscillatorHasItsDampingRatio) {
  const double m = 4.0, k = 400.0, c = 8.0;  // zeta = c / (2 sqrt(k m)) = 0.1
  LoadedModel lm = loadModelFile(oscillator(m, k, c));
  State s = lm.model->initialState();
  prepareStart(*lm.model, s, StartOptions{true, 0.0});
  const auto modes = oscillatoryModes(linearize(*lm.model, s, lm.inputs));
  ASSERT_EQ(modes.size(), 1u);
  EXPECT_NEAR(modes[0].dampingRatio / (c / (2 * std::sqrt(k * m))), 1.0, 1e-6);
  EXPECT_NEAR(modes[0].naturalFrequencyHz / (std::sqrt(k / m) / (2 * M_PI)), 1.0, 1e-6);
}

TEST(Linearization, ACompoundPendulumHasItsClosedFormFrequency) {
  LoadedModel lm = loadModelFile(pendulum(false));
  const State s = lm.model->initialState();
  const LinearModel lin = linearize(*lm.model, s);
  ASSERT_EQ(lin.numStates(), 2);
  const auto modes = oscillatoryModes(lin);
  ASSERT_EQ(modes.size(), 1u);
  const double omega = std::sqrt(2.0 * g0 * 0.5 / (0.2 + 2.0 * 0.25));
  EXPECT_NEAR(modes[0].naturalFrequencyHz / (omega / (2 * M_PI)), 1.0, 1e-6);
}

TEST(Linearization, ADoublePendulumHasItsTwoClosedFormFrequencies) {
  LoadedModel lm = loadModelFile(pendulum(true));
  const LinearModel lin = linearize(*lm.model, lm.model->initialState());
  ASSERT_EQ(lin.numStates(), 4);
  EXPECT_EQ(lin.mechanismDof, 2);
  // M theta'' + K theta = 0 in the two hinge angles: det(K - w^2 M) = 0.
  const double m1 = 2.0, l1 = 1.0, c1 = 0.5, I1 = 0.2, m2 = 1.5, c2 = 0.6, I2 = 0.1;
  const double M11 = I1 + m1 * c1 * c1 + m2 * l1 * l1, M12 = m2 * l1 * c2, M22 = I2 + m2 * c2 * c2;
  const double K1 = g0 * (m1 * c1 + m2 * l1), K2 = g0 * m2 * c2;
  const double a = M11 * M22 - M12 * M12, b = -(K1 * M22 + K2 * M11), cc = K1 * K2;
  const double w2lo = (-b - std::sqrt(b * b - 4 * a * cc)) / (2 * a), w2hi = (-b + std::sqrt(b * b - 4 * a * cc)) / (2 * a);
  const auto modes = oscillatoryModes(lin);
  ASSERT_EQ(modes.size(), 2u);
  EXPECT_NEAR(modes[0].naturalFrequencyHz / (std::sqrt(w2lo) / (2 * M_PI)), 1.0, 1e-6);
  EXPECT_NEAR(modes[1].naturalFrequencyHz / (std::sqrt(w2hi) / (2 * M_PI)), 1.0, 1e-6);
}

namespace {

// The four-bar of models/four_bar.yaml in its crank angle: ground pivots A (0, 0) and
// D (4, 0), link lengths |AB|, |BC|, |DC| from its file, each link's CoM at its middle.
struct FourBar {
  const double l1 = std::sqrt(1.25), l2 = std::sqrt(7.25), l3 = std::sqrt(5.0);
  double gy = -9.81;  // gravity along y
  const double m[3] = {1.0, 2.0, 1.5}, Izz[3] = {0.1041666667, 1.2083333333, 0.625};
  // Positions (x, y, angle) of the three links at crank angle th, on the file's branch.
  void pose(double th, double (&out)[3][3]) const {
    const double bx = l1 * std::cos(th), by = l1 * std::sin(th), dx = 4.0 - bx, dy = -by;
    const double d = std::hypot(dx, dy), a = (l2 * l2 - l3 * l3 + d * d) / (2 * d), h = std::sqrt(l2 * l2 - a * a);
    const double cx = bx + a * dx / d - h * dy / d, cy = by + a * dy / d + h * dx / d;  // C above the line BD
    out[0][0] = bx / 2, out[0][1] = by / 2, out[0][2] = th;
    out[1][0] = (bx + cx) / 2, out[1][1] = (by + cy) / 2, out[1][2] = std::atan2(cy - by, cx - bx);
    out[2][0] = (4 + cx) / 2, out[2][1] = cy / 2, out[2][2] = std::atan2(cy, cx - 4);
  }
  double potential(double th) const {
    double p[3][3];
    pose(th, p);
    return -gy * (m[0] * p[0][1] + m[1] * p[1][1] + m[2] * p[2][1]);
  }
  // Generalized mass sum m |dr/dth|^2 + I (dphi/dth)^2, by central differences of pose().
  double mass(double th) const {
    const double e = 1e-6;
    double a[3][3], b[3][3], M = 0;
    pose(th + e, a);
    pose(th - e, b);
    for (int i = 0; i < 3; ++i) {
      const double vx = (a[i][0] - b[i][0]) / (2 * e), vy = (a[i][1] - b[i][1]) / (2 * e), w = (a[i][2] - b[i][2]) / (2 * e);
      M += m[i] * (vx * vx + vy * vy) + Izz[i] * w * w;
    }
    return M;
  }
};

}  // namespace

// The four-bar of the file settles at a pose where gravity's potential has its maximum
// along the mechanism's one path (an unstable equilibrium: lambda = +-sqrt(V''/M)); with
// gravity reversed the same pose is a minimum and the mode oscillates at sqrt(V''/M).
class FourBarAtRest : public ::testing::TestWithParam<double> {};

TEST_P(FourBarAtRest, HasOneModeAsTheOneDofDerivationPredicts) {
  const double gy = GetParam();
  std::ifstream in(std::string(ODYN_SOURCE_DIR) + "/models/four_bar.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string fileGravity = "gravity: [0, -9.81, 0]";
  ASSERT_NE(text.find(fileGravity), std::string::npos);
  text.replace(text.find(fileGravity), fileGravity.size(), "gravity: [0, " + std::to_string(gy) + ", 0]");
  LoadedModel lm = loadModelFile(writeModel("four_bar_" + std::to_string(gy > 0), text));
  State s = lm.model->initialState();
  prepareStart(*lm.model, s, StartOptions{true, 0.0});
  const LinearModel lin = linearize(*lm.model, s);
  ASSERT_EQ(lin.numStates(), 2);  // 1 DOF: the three redundant rows do not count
  // The crank angle at odyn's equilibrium, refined on the closed form (V'(th) = 0).
  FourBar fb;
  fb.gy = gy;
  const Vec& q = s.q;                      // the crank is the file's first body
  double th = 2 * std::atan2(q[6], q[3]);  // its rotation about z from its Euler parameters
  const double e = 1e-4;
  for (int it = 0; it < 20; ++it) {
    const double d1 = (fb.potential(th + e) - fb.potential(th - e)) / (2 * e);
    const double d2 = (fb.potential(th + e) - 2 * fb.potential(th) + fb.potential(th - e)) / (e * e);
    th -= d1 / d2;
  }
  EXPECT_NEAR(2 * std::atan2(q[6], q[3]), th, 1e-7) << "odyn's equilibrium is not the closed form's";
  const double k = (fb.potential(th + e) - 2 * fb.potential(th) + fb.potential(th - e)) / (e * e);
  const double lambda2 = -k / fb.mass(th);  // theta'' = lambda2 theta
  const auto modes = modalAnalysis(lin);
  if (gy > 0) {
    ASSERT_LT(lambda2, 0);
    ASSERT_EQ(modes.size(), 1u);
    ASSERT_TRUE(modes[0].oscillatory);
    EXPECT_NEAR(modes[0].naturalFrequencyHz / (std::sqrt(-lambda2) / (2 * M_PI)), 1.0, 1e-5);
    EXPECT_LT(std::abs(modes[0].dampingRatio), 1e-8);
  } else {
    ASSERT_GT(lambda2, 0);
    ASSERT_EQ(modes.size(), 2u);
    EXPECT_NEAR(std::abs(modes[0].eigenvalue.real()) / std::sqrt(lambda2), 1.0, 1e-5);
    EXPECT_NEAR(modes[0].eigenvalue.real() + modes[1].eigenvalue.real(), 0.0, 1e-6 * std::sqrt(lambda2));
  }
}

INSTANTIATE_TEST_SUITE_P(Gravity, FourBarAtRest, ::testing::Values(-9.81, 9.81),
                         [](const ::testing::TestParamInfo<double>& i) { return std::string(i.param < 0 ? "AsFiled" : "Reversed"); });

TEST(Linearization, LinearizingTwiceGivesBitwiseTheSameMatrices) {
  LoadedModel lm = loadModelFile(std::string(ODYN_SOURCE_DIR) + "/models/four_bar.yaml");
  State s = lm.model->initialState();
  LinearizationOptions o;
  o.outputs = {"rocker.x", "rD.fx"};
  const LinearModel a = linearize(*lm.model, s, lm.inputs, o), b = linearize(*lm.model, s, lm.inputs, o);
  ASSERT_EQ(a.A.size(), b.A.size());
  EXPECT_EQ(std::memcmp(a.A.data(), b.A.data(), sizeof(double) * a.A.size()), 0);
  EXPECT_EQ(std::memcmp(a.C.data(), b.C.data(), sizeof(double) * a.C.size()), 0);
}

TEST(Linearization, UnknownInputsAndOutputsAreNamed) {
  LoadedModel lm = loadModelFile(oscillator(1, 1, 0));
  LinearizationOptions o;
  o.outputs = {"block.nothing"};
  EXPECT_THROW(
      try { linearize(*lm.model, lm.model->initialState(), lm.inputs, o); } catch (const ModelError& e) {
        EXPECT_NE(std::string(e.what()).find("block.nothing"), std::string::npos);
        throw;
      },
      ModelError);
  o.outputs.clear();
  o.inputs = {"throttle"};
  EXPECT_THROW(linearize(*lm.model, lm.model->initialState(), lm.inputs, o), ModelError);
}
