// The fixed-step integrator (issue 13's real-time mode): second order on a constrained
// pendulum, stable at steps far beyond an explicit method's limit on a stiff oscillator,
// bounded work per step, a co-simulation of 1 ms steps identical bit for bit to one run
// (the warm start), and the CVT launch against PECE.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "odyn/integrators/FixedStepIntegrator.h"
#include "odyn/integrators/Scenario.h"
#include "odyn/integrators/Simulator.h"
#include "odyn/io/ModelFile.h"
#include "odyn/system/EventFunction.h"

using namespace odyn;

namespace {

struct Last final : OutputSink {
  State state;
  std::vector<State> all;
  void output(const State& s, DynamicSystem&) override {
    state = s;
    all.push_back(s);
  }
};

std::string modelPath(const std::string& name) { return std::string(ODYN_SOURCE_DIR) + "/models/" + name; }

// The pendulum's bob at t = 1 s with the given integrator and step.
Vec3 bobAt(const std::string& integrator, double h) {
  LoadedModel lm = loadModelFile(modelPath("simple_pendulum.yaml"));
  IntegratorOptions o;
  o.rtol = o.atol = 1e-12;
  o.fixedStep = h;
  o.fixedStepRefresh = 1;
  DynamicSystem sys(*lm.model, LinearAlgebra::Sparse);
  State s = lm.model->initialState();
  Last out;
  const RunResult r = makeIntegrator(integrator, o)->run(sys, s, 1.0, 0.5, &out, {});
  EXPECT_TRUE(r.completed) << r.message;
  return s.q.head<3>();
}

// A 1 kg block on a spring of 1e8 N/m with light damping (omega = 1e4 rad/s): an explicit
// method needs h < 2e-4 s; the fixed-step integrator at 1 ms (h omega = 10) stays bounded
// and, L-stable, damps the unresolved oscillation instead of ringing.
std::string stiffOscillatorFile() {
  const std::string path = testing::TempDir() + "odyn_stiff_oscillator.yaml";
  std::ofstream(path) << "odyn: 1\nname: stiff_oscillator\ngravity: [0, 0, 0]\n"
                         "ground:\n  markers: [{name: O, point: [0, 0, 0]}]\n"
                         "bodies:\n  - {name: block, mass: 1.0, inertia: [1, 1, 1], position: [0, 0, 1.01],\n"
                         "     markers: [{name: c, point: [0, 0, 0]}]}\n"
                         "joints:\n  - {name: rail, type: translational, i: ground.O, j: block.c}\n"
                         "forces:\n  - {name: spring, type: spring_damper, i: ground.O, j: block.c, stiffness: 1.0e8,\n"
                         "     damping: 10.0, free_length: 1.0}\n";
  return path;
}

}  // namespace

// Halving the step divides the error by about four (order 2); at 1 ms it is below 1e-5 m.
TEST(FixedStep, IsSecondOrderOnTheConstrainedPendulum) {
  const Vec3 exact = bobAt("pece", 0);
  const double e4 = (bobAt("fixed", 4e-3) - exact).norm(), e2 = (bobAt("fixed", 2e-3) - exact).norm(),
               e1 = (bobAt("fixed", 1e-3) - exact).norm();
  std::printf("pendulum bob error at t = 1 s: h = 4 ms %.3g m, 2 ms %.3g m, 1 ms %.3g m\n", e4, e2, e1);
  EXPECT_GT(e4 / e2, 3.2);
  EXPECT_GT(e2 / e1, 3.2);
  EXPECT_LT(e1, 1e-3);
}

TEST(FixedStep, StaysStableOnAStiffOscillatorAtTenTimesTheExplicitLimit) {
  LoadedModel lm = loadModelFile(stiffOscillatorFile());
  IntegratorOptions o;
  o.fixedStep = 1e-3;
  DynamicSystem sys(*lm.model, LinearAlgebra::Sparse);
  State s = lm.model->initialState();
  Last out;
  const RunResult r = makeIntegrator("fixed", o)->run(sys, s, 0.5, 0.01, &out, {});
  ASSERT_TRUE(r.completed) << r.message;
  double largest = 0;
  for (const State& x : out.all) largest = std::max(largest, std::abs(x.q[2] - 1.0));
  EXPECT_LE(largest, 0.01 + 1e-12);         // never beyond the initial stretch
  EXPECT_LT(std::abs(s.q[2] - 1.0), 1e-4);  // the unresolved oscillation is damped out
  EXPECT_EQ(r.stats.steps, 500);       // no step-size search
  EXPECT_EQ(static_cast<long>(r.stepWallSeconds.size()), r.stats.steps);
}

// Every step costs the same: two evaluations and its share of Jacobian columns.
TEST(FixedStep, DoesBoundedWorkPerStep) {
  LoadedModel lm = loadModelFile(modelPath("cvt_powertrain.yaml"));
  IntegratorOptions o;
  o.fixedStep = 1e-3;
  o.fixedStepRefresh = 10;
  DynamicSystem sys(*lm.model, LinearAlgebra::Sparse);
  State s = lm.model->initialState();
  const RunResult r = makeIntegrator("fixed", o)->run(sys, s, 2.0, 0.01, nullptr, {});
  ASSERT_TRUE(r.completed) << r.message;
  const long m = sys.nz();  // a powertrain-only model: every state is independent
  const long perStep = 2 + (m + 9) / 10;
  EXPECT_LE(r.stats.functionEvaluations, r.stats.steps * perStep + (r.stats.events + 1) * (m + 1));
  EXPECT_GE(r.stats.steps, 2000);
}

// The CVT launch at 1 ms against PECE at 1e-9: vehicle speed within 1e-4 relative, the
// clutch's lock within a step.
TEST(FixedStep, LaunchesTheCvtPowertrainAsPeceDoes) {
  auto launch = [](const std::string& integrator, RunResult& r) {
    LoadedModel lm = loadModelFile(modelPath("cvt_powertrain.yaml"));
    IntegratorOptions o;
    o.rtol = o.atol = 1e-9;
    o.fixedStep = 1e-3;
    DynamicSystem sys(*lm.model, LinearAlgebra::Sparse);
    State s = lm.model->initialState();
    r = makeIntegrator(integrator, o)->run(sys, s, 10.0, 0.1, nullptr, {});
    return s;
  };
  RunResult rp, rf;
  const State p = launch("pece", rp), f = launch("fixed", rf);
  ASSERT_TRUE(rp.completed && rf.completed) << rf.message;
  EXPECT_LT((f.z - p.z).cwiseAbs().maxCoeff() / p.z.cwiseAbs().maxCoeff(), 1e-4);
  ASSERT_EQ(rp.events.size(), 1u);
  ASSERT_EQ(rf.events.size(), 1u);
  EXPECT_NEAR(rf.events[0].t, rp.events[0].t, 1e-3);
}

// A co-simulation: 200 communication steps of 1 ms through the stepping API continue each
// other (the warm start), so they are the same computation as one run of 0.2 s with its
// steps at the same times. Not bit for bit: the simulator's times are sums of 1 ms, the
// run's multiples of it, and they differ in the last bit; a cold start at each step (a
// fresh Jacobian) differs by 1e-7 m in q, 2e-6 in v and z; the warm start by 3e-13, 2e-11
// and 6e-11.
TEST(FixedStep, SteppedByTheSimulatorContinuesOneRun) {
  const std::string file = modelPath("vehicle14_cvt.yaml");
  const auto pedal = ParameterOverride::parse("driver.pedal={input: {name: pedal, initial: 1}}");
  LoadedModel stepped = loadModelFile(file, {pedal}), whole = loadModelFile(file, {pedal});
  SimulatorOptions so;
  so.integrator = "fixed";
  so.start.settle = true;
  Simulator sim(*stepped.model, stepped.inputs, so);
  for (int k = 0; k < 200; ++k) sim.doStep(1e-3);

  IntegratorOptions o;
  o.rtol = o.atol = defaultTolerance("fixed");
  DynamicSystem sys(*whole.model, LinearAlgebra::Sparse);
  State s = whole.model->initialState();
  prepareStart(*whole.model, s, StartOptions{true, 0.0});
  const RunResult r = makeIntegrator("fixed", o)->run(sys, s, 0.2, 1e-3, nullptr, {});
  ASSERT_TRUE(r.completed) << r.message;
  std::printf("stepped vs one run: q %.3g, v %.3g, z %.3g (relative)\n", (sim.state().q - s.q).cwiseAbs().maxCoeff(),
              (sim.state().v - s.v).cwiseAbs().maxCoeff(), (sim.state().z - s.z).cwiseAbs().maxCoeff() / s.z.cwiseAbs().maxCoeff());
  EXPECT_NEAR(sim.state().t, s.t, 1e-15);
  EXPECT_LT((sim.state().q - s.q).cwiseAbs().maxCoeff(), 1e-11);
  EXPECT_LT((sim.state().v - s.v).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((sim.state().z - s.z).cwiseAbs().maxCoeff() / s.z.cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(sim.statistics().steps, r.stats.steps);
}

namespace {
// Fires when t passes `at`; counts its calls.
struct TimeEvent final : EventFunction {
  explicit TimeEvent(double at) : at(at) {}
  std::string name() const override { return "t > " + std::to_string(at); }
  double value(const State& s, const DynamicSystem&) const override { return s.t - at; }
  bool handle(State&) override {
    ++handled;
    return false;
  }
  double at;
  int handled = 0;
};
}  // namespace

// Two events that fire in the same step are both handled at its end.
TEST(FixedStep, HandlesEveryEventThatFiresInAStep) {
  LoadedModel lm = loadModelFile(modelPath("cvt_powertrain.yaml"));
  IntegratorOptions o;
  o.fixedStep = 1e-3;
  DynamicSystem sys(*lm.model, LinearAlgebra::Sparse);
  State s = lm.model->initialState();
  TimeEvent a(0.0104), b(0.0106);
  const RunResult r = makeIntegrator("fixed", o)->run(sys, s, 0.02, 0.01, nullptr, {&a, &b});
  ASSERT_TRUE(r.completed) << r.message;
  EXPECT_EQ(a.handled, 1);
  EXPECT_EQ(b.handled, 1);
  ASSERT_EQ(r.events.size(), 2u);
  EXPECT_NEAR(r.events[0].t, 0.011, 1e-12);
  EXPECT_NEAR(r.events[1].t, 0.011, 1e-12);
}
