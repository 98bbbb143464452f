// Point masses and the planar joints (issue 19) against closed forms and published numbers:
// the car axis problem of the Bari test set (two point masses, a driven pivot) at t = 3 with
// both integrators; a point mass thrown under gravity; a conical pendulum of a point mass on a
// distance constraint, which keeps its height and its rate and conserves energy; a point mass
// on a spring along a line, linearized; a planar double pendulum on planar and spherical
// joints equal to the same on revolutes.
#include <gtest/gtest.h>

#include "TestFiles.h"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "odyn/integrators/Scenario.h"
#include "odyn/io/ModelFile.h"
#include "odyn/linear/Linearize.h"
#include "odyn/linear/Modes.h"
#include "odyn/system/Channels.h"
#include "odyn/system/Evaluation.h"

using namespace odyn;

namespace {

constexpr double g0 = 9.80665;

std::string writeModel(const std::string& name, const std::string& text) { return test::writeTestModel("pm", name, text); }

// A number written so that it reads back exactly.
std::string exact(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// Every output row's channels, kept (small runs only).
struct Rows final : OutputSink {
  explicit Rows(const Model& m) : set(m) {}
  void output(const State& s, DynamicSystem& sys) override {
    std::vector<double> row;
    set.evaluate(s, sys, row);
    rows.push_back(row);
  }
  double at(std::size_t r, const std::string& channel) const {
    const int k = set.find(channel);
    if (k < 0) throw std::runtime_error("no channel " + channel);
    return rows[r][static_cast<std::size_t>(k)];
  }
  ChannelSet set;
  std::vector<std::vector<double>> rows;
};

RunResult run(const Model& m, const std::string& integrator, double tEnd, double dt, double tol, State& s,
              OutputSink* sink, PartitionAlgebra partition = PartitionAlgebra::Automatic) {
  IntegratorOptions o;
  o.rtol = o.atol = tol;
  o.partition = partition;
  DynamicSystem sys(m, LinearAlgebra::Sparse);
  s = m.initialState();
  return makeIntegrator(integrator, o)->run(sys, s, tEnd, dt, sink, {});
}

}  // namespace

class PointMassIntegrators : public ::testing::TestWithParam<std::string> {};

// Hairer & Wanner / the Bari test set (docs/reference-problems.md): the published solution at
// t = 3 (the quadruple-precision reference of deTestSet's reference("caraxis"), which an
// independent Radau run at 1e-12 reproduces to 2e-13 in the positions).
TEST_P(PointMassIntegrators, TheCarAxisProblemReproducesThePublishedSolution) {
  LoadedModel lm = loadModelFile(std::string(ODYN_SOURCE_DIR) + "/models/car_axis.yaml");
  State s;
  Rows rows(*lm.model);
  // PECE with the sparse partitioning too (the automatic choice is the dense one here).
  const bool sparse = GetParam() == std::string("pece-sparse");
  const RunResult r = run(*lm.model, sparse ? "pece" : GetParam(), 3.0, 3.0, 1e-10, s, &rows,
                          sparse ? PartitionAlgebra::Sparse : PartitionAlgebra::Automatic);
  ASSERT_TRUE(r.completed) << r.message;
  ASSERT_NEAR(rows.rows.back()[0], 3.0, 1e-12);
  const std::size_t e = rows.rows.size() - 1;
  EXPECT_NEAR(rows.at(e, "left.x"), 0.493455784275402809122e-1, 1e-7);
  EXPECT_NEAR(rows.at(e, "left.y"), 0.496989460230171153861, 1e-7);
  EXPECT_NEAR(rows.at(e, "right.x"), 0.104174252488542151681e1, 1e-7);
  EXPECT_NEAR(rows.at(e, "right.y"), 0.373911027265361256927, 1e-7);
  EXPECT_NEAR(rows.at(e, "left.vx"), -0.770583684040972357970e-1, 1e-6);
  EXPECT_NEAR(rows.at(e, "left.vy"), 0.744686658723778553466e-2, 1e-6);
  EXPECT_NEAR(rows.at(e, "right.vx"), 0.175568157537232222276e-1, 1e-6);
  EXPECT_NEAR(rows.at(e, "right.vy"), 0.770341043779251976443, 1e-6);
  // The wheels stay in their plane and the axle keeps its length.
  EXPECT_LT(std::abs(rows.at(e, "left.z")) + std::abs(rows.at(e, "right.z")), 1e-12);
  EXPECT_LT(r.stats.maxPositionViolation, 1e-9);
}

// A point mass thrown with v0 under gravity: r = r0 + v0 t - g t^2 / 2 exactly.
TEST_P(PointMassIntegrators, AThrownPointMassFollowsItsParabola) {
  const std::string path = writeModel("throw",
      "odyn: 1\nname: throw\ngravity: [0, 0, -9.80665]\n"
      "bodies:\n  - {name: ball, type: point_mass, mass: 0.2, position: [1, 2, 3], velocity: [4, -1, 6]}\n");
  LoadedModel lm = loadModelFile(path);
  ASSERT_EQ(lm.model->numCoordinates(), 3);
  ASSERT_EQ(lm.model->numVelocities(), 3);
  State s;
  const bool sparse = GetParam() == std::string("pece-sparse");
  const RunResult r = run(*lm.model, sparse ? "pece" : GetParam(), 1.5, 0.5, 1e-10, s, nullptr,
                          sparse ? PartitionAlgebra::Sparse : PartitionAlgebra::Automatic);
  ASSERT_TRUE(r.completed) << r.message;
  const double t = 1.5;
  EXPECT_NEAR(s.q[0], 1 + 4 * t, 1e-9);
  EXPECT_NEAR(s.q[1], 2 - t, 1e-9);
  EXPECT_NEAR(s.q[2], 3 + 6 * t - 0.5 * g0 * t * t, 1e-9);
  EXPECT_NEAR(s.v[2], 6 - g0 * t, 1e-9);
}

// A conical pendulum: a point mass on a massless rod of length L (a distance constraint) at
// half-angle theta turns at Omega^2 = g / (L cos theta) about the vertical; its height, its
// rate and its energy stay as they were, and after time t it has turned by Omega t.
TEST_P(PointMassIntegrators, AConicalPendulumKeepsItsCircle) {
  const double m = 0.5, L = 0.8, theta = 0.6, rho = L * std::sin(theta), z0 = -L * std::cos(theta);
  const double Omega = std::sqrt(g0 / (L * std::cos(theta)));
  const std::string path = writeModel("conical",
      "odyn: 1\nname: conical\ngravity: [0, 0, -9.80665]\n"
      "ground:\n  markers: [{name: P, point: [0, 0, 0]}]\n"
      "bodies:\n  - {name: bob, type: point_mass, mass: 0.5, position: [" + exact(rho) + ", 0, " + exact(z0) +
      "],\n     velocity: [0, " + exact(Omega * rho) + ", 0], markers: [{name: c}]}\n"
      "joints:\n  - {name: rod, type: distance, i: ground.P, j: bob.c, length: 0.8}\n");
  LoadedModel lm = loadModelFile(path);
  State s;
  const double T = 2.0;  // 2.6 turns
  const bool sparse = GetParam() == std::string("pece-sparse");
  const RunResult r = run(*lm.model, sparse ? "pece" : GetParam(), T, 0.1, 1e-11, s, nullptr,
                          sparse ? PartitionAlgebra::Sparse : PartitionAlgebra::Automatic);
  ASSERT_TRUE(r.completed) << r.message;
  EXPECT_NEAR(s.q[2], z0, 1e-8);
  EXPECT_NEAR(s.q.head<2>().norm(), rho, 1e-8);
  EXPECT_NEAR(s.v.norm(), Omega * rho, 1e-8);
  const double energy0 = 0.5 * m * Omega * Omega * rho * rho + m * g0 * z0;
  const double energy = 0.5 * m * s.v.squaredNorm() + m * g0 * s.q[2];
  EXPECT_NEAR(energy, energy0, 1e-9);
  EXPECT_NEAR(std::remainder(std::atan2(s.q[1], s.q[0]) - Omega * T, 2 * M_PI), 0.0, 1e-7);
}

INSTANTIATE_TEST_SUITE_P(BothIntegrators, PointMassIntegrators, ::testing::Values("pece", "ida", "pece-sparse"));

// A point mass on a vertical line (point_on_line) on a spring k: one mode at sqrt(k/m).
TEST(PointMass, LinearizedOnASpringHasItsNaturalFrequency) {
  const double m = 0.25, k = 900.0;
  const std::string path = writeModel("spring",
      "odyn: 1\nname: spring\ngravity: [0, 0, -9.80665]\n"
      "ground:\n  markers: [{name: O, point: [0, 0, 0]}]\n"
      "bodies:\n  - {name: bob, type: point_mass, mass: 0.25, position: [0, 0, 1.0], markers: [{name: c}]}\n"
      "joints:\n  - {name: rail, type: point_on_line, i: ground.O, j: bob.c}\n"
      "forces:\n  - {name: spring, type: spring_damper, i: ground.O, j: bob.c, stiffness: 900, free_length: 1.2}\n");
  LoadedModel lm = loadModelFile(path);
  State s = lm.model->initialState();
  prepareStart(*lm.model, s, StartOptions{true, 0.0});
  EXPECT_NEAR(s.q[2], 1.2 - m * g0 / k, 1e-9);  // the static equilibrium
  const LinearModel lin = linearize(*lm.model, s, lm.inputs);
  ASSERT_EQ(lin.numStates(), 2);
  EXPECT_EQ(lin.stateNames[0], "bob.z");
  const auto modes = modalAnalysis(lin);
  ASSERT_EQ(modes.size(), 1u);
  EXPECT_NEAR(modes[0].naturalFrequencyHz / (std::sqrt(k / m) / (2 * M_PI)), 1.0, 1e-6);
}

// A double pendulum swinging in the x-z plane: links on revolutes about y, or each link on a
// planar joint to ground (the x-z plane) with spherical joints at the pivots (each spherical
// joint's y row is then redundant with the planar joint's, and dropped). The two are one
// mechanism: at every state of a run their accelerations agree to 1e-10, and runs of the two,
// each at rtol 1e-13, agree to what the integrations' own errors allow (they choose
// different independent coordinates and so different steps).
class PlanarJoint : public ::testing::TestWithParam<std::string> {};

std::string doublePendulum(bool planar) {
  const std::string axes = "z_axis: [0, 1, 0], x_axis: [1, 0, 0]";
  std::string text =
      "odyn: 1\nname: double\ngravity: [0, 0, -9.80665]\n"
      "ground:\n  markers: [{name: P, point: [0, 0, 0], " + axes + "}]\n"
      "bodies:\n"
      "  - {name: link1, mass: 2.0, inertia: [0.2, 0.2, 0.05], position: [0.5, 0, 0],\n"
      "     markers: [{name: top, point: [-0.5, 0, 0], " + axes + "}, {name: end, point: [0.5, 0, 0], " + axes + "}]}\n"
      "  - {name: link2, mass: 1.5, inertia: [0.1, 0.1, 0.03], position: [1.0, 0, -0.6],\n"
      "     orientation: {axis: [0, 1, 0], angle: 1.5707963267948966},\n"
      "     markers: [{name: top, point_global: [1.0, 0, 0], " + axes + "}]}\n"
      "joints:\n";
  if (planar)
    text += "  - {name: plane1, type: planar, i: ground.P, j: link1.top}\n"
            "  - {name: pin1, type: spherical, i: ground.P, j: link1.top}\n"
            "  - {name: plane2, type: planar, i: ground.P, j: link2.top}\n"
            "  - {name: pin2, type: spherical, i: link1.end, j: link2.top}\n";
  else
    text += "  - {name: pin1, type: revolute, i: ground.P, j: link1.top}\n"
            "  - {name: pin2, type: revolute, i: link1.end, j: link2.top}\n";
  return writeModel(planar ? "planar_double" : "revolute_double", text);
}

struct States final : OutputSink {
  void output(const State& s, DynamicSystem&) override { states.push_back(s); }
  std::vector<State> states;
};

TEST_P(PlanarJoint, APlanarDoublePendulumEqualsTheOneOnRevolutes) {
  LoadedModel a = loadModelFile(doublePendulum(true)), b = loadModelFile(doublePendulum(false));
  ASSERT_EQ(a.model->numCoordinates(), b.model->numCoordinates());  // the same bodies in the same order
  States ra, rb;
  State sa, sb;
  ASSERT_TRUE(run(*a.model, GetParam(), 2.0, 0.05, 1e-13, sa, &ra).completed);
  ASSERT_TRUE(run(*b.model, GetParam(), 2.0, 0.05, 1e-13, sb, &rb).completed);
  ASSERT_EQ(ra.states.size(), rb.states.size());
  // The equations of motion: both models' accelerations at each state of the revolute run.
  DynamicSystem da(*a.model, LinearAlgebra::Sparse), db(*b.model, LinearAlgebra::Sparse);
  da.selectIndependentRows(0.0, rb.states.front().q);
  db.selectIndependentRows(0.0, rb.states.front().q);
  double worstAcc = 0, scale = 0, worstPath = 0, travel = 0;
  for (std::size_t k = 0; k < rb.states.size(); ++k) {
    const State& s = rb.states[k];
    Vec va, la, za, pa, vb, lb, zb, pb;
    da.rates(s.t, s.q, s.v, s.z, va, la, za, pa);
    db.rates(s.t, s.q, s.v, s.z, vb, lb, zb, pb);
    worstAcc = std::max(worstAcc, (va - vb).cwiseAbs().maxCoeff());
    scale = std::max(scale, vb.cwiseAbs().maxCoeff());
    worstPath = std::max(worstPath, (ra.states[k].q - s.q).cwiseAbs().maxCoeff());
    travel = std::max(travel, (s.q - rb.states.front().q).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(travel, 0.5);  // it swings: the comparison is not of two rests
  EXPECT_GT(scale, 5.0);
  EXPECT_LT(worstAcc, 1e-10 * scale);
  // Two integrations at rtol 1e-13 over 2 s of a chaotic double pendulum: each is within a
  // few 1e-10 of the exact motion (PECE's global error here is ~1e-10, IDA's ~1e-9).
  EXPECT_LT(worstPath, GetParam() == std::string("pece") ? 1e-9 : 1e-8);
}

INSTANTIATE_TEST_SUITE_P(BothIntegrators, PlanarJoint, ::testing::Values("pece", "ida"));
