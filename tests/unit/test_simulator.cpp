// The stepping API (issue 13): inputs held over communication steps against the closed form,
// the coupled car stepped at 1 ms against one run of the same model, snapshots that
// reproduce a run bitwise, and errors that name the input or output.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "odyn/core/Error.h"
#include "odyn/integrators/Simulator.h"
#include "odyn/io/ModelFile.h"

using namespace odyn;

namespace {

// A 2 kg box pushed along x by an input force, no gravity, no constraint.
std::string pushedBoxFile() {
  const std::string path = testing::TempDir() + "odyn_pushed_box.yaml";
  std::ofstream(path) << "odyn: 1\nname: pushed_box\ngravity: [0, 0, 0]\n"
                         "bodies:\n  - {name: box, mass: 2.0, inertia: [1, 1, 1], position: [0, 0, 0],\n"
                         "     markers: [{name: c, point: [0, 0, 0]}]}\n"
                         "forces:\n  - {name: push, type: point_force, marker: box.c, direction: [1, 0, 0],\n"
                         "     magnitude: {input: {name: force, initial: 2.0}}}\n";
  return path;
}

struct Recorder final : OutputSink {
  std::vector<State> states;
  void output(const State& s, DynamicSystem&) override { states.push_back(s); }
};

}  // namespace

class SimulatorIntegrators : public ::testing::TestWithParam<const char*> {};

// F = 2 N for 0.5 s, then -1 N (set between steps): x(1) = 0.3125 m, v(1) = 0.25 m/s.
TEST_P(SimulatorIntegrators, HeldInputsGiveTheClosedForm) {
  LoadedModel lm = loadModelFile(pushedBoxFile());
  ASSERT_EQ(lm.inputs.size(), 1u);
  SimulatorOptions o;
  o.integrator = GetParam();
  o.integration.rtol = o.integration.atol = 1e-10;
  Simulator sim(*lm.model, lm.inputs, o);
  EXPECT_EQ(sim.inputNames(), std::vector<std::string>{"force"});
  EXPECT_EQ(sim.input("force"), 2.0);
  for (int k = 0; k < 100; ++k) {
    if (k == 50) sim.setInput("force", -1.0);
    sim.doStep(0.01);
    const double t = sim.time();
    const double x = t <= 0.5 + 1e-12 ? 0.5 * t * t : 0.125 + 0.5 * (t - 0.5) - 0.25 * (t - 0.5) * (t - 0.5);
    ASSERT_NEAR(sim.output("box.x"), x, 1e-9) << "t = " << t;
  }
  EXPECT_NEAR(sim.time(), 1.0, 1e-12);
  EXPECT_NEAR(sim.output("box.vx"), 0.25, 1e-9);
  sim.reset();
  EXPECT_EQ(sim.time(), 0.0);
  EXPECT_EQ(sim.input("force"), 2.0);
  EXPECT_EQ(sim.output("box.x"), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Both, SimulatorIntegrators, ::testing::Values("pece", "ida"));

// The coupled car with its pedal an input (held at wide-open throttle) stepped at 1 ms for
// 0.3 s matches one run of the file to the integrator tolerance, at every millisecond.
TEST(Simulator, CoupledCarSteppedAtOneMillisecondMatchesOneRun) {
  const std::string file = std::string(ODYN_SOURCE_DIR) + "/models/vehicle14_cvt.yaml";
  LoadedModel stepped = loadModelFile(file, {ParameterOverride::parse("driver.pedal={input: {name: pedal, initial: 1}}")});
  LoadedModel reference = loadModelFile(file);
  ASSERT_EQ(stepped.inputs.count("pedal"), 1u);
  SimulatorOptions o;
  o.integration.rtol = o.integration.atol = 1e-8;
  o.start.settle = true;
  Simulator sim(*stepped.model, stepped.inputs, o);

  DynamicSystem sys(*reference.model, LinearAlgebra::Sparse);
  State s = reference.model->initialState();
  prepareStart(*reference.model, s, o.start);
  Recorder rec;
  const RunResult r = makeIntegrator("pece", o.integration)->run(sys, s, 0.3, 1e-3, &rec, {});
  ASSERT_TRUE(r.completed) << r.message;
  ASSERT_EQ(rec.states.size(), 301u);
  const int speed = sim.outputIndex("fl_wheel.wx_body");
  double worst = 0;
  for (std::size_t k = 1; k < rec.states.size(); ++k) {
    sim.doStep(1e-3);
    ASSERT_NEAR(sim.time(), rec.states[k].t, 1e-12);
    const State& x = rec.states[k];
    for (int i = 0; i < x.q.size(); ++i) worst = std::max(worst, std::abs(sim.state().q[i] - x.q[i]));
    for (int i = 0; i < x.z.size(); ++i)
      worst = std::max(worst, std::abs(sim.state().z[i] - x.z[i]) / (1 + std::abs(x.z[i])));
  }
  std::printf("largest difference over 300 steps: %.3g\n", worst);
  EXPECT_LT(worst, 1e-5);
  EXPECT_TRUE(std::isfinite(sim.output(speed)));
}

// Save at 0.1 s, step on 50 ms, restore, step again: the same states, bit for bit.
TEST(Simulator, RestoringASnapshotReproducesTheRunBitwise) {
  const std::string file = std::string(ODYN_SOURCE_DIR) + "/models/vehicle14_cvt.yaml";
  LoadedModel lm = loadModelFile(file, {ParameterOverride::parse("driver.pedal={input: {name: pedal, initial: 1}}")});
  SimulatorOptions o;
  o.start.settle = true;
  Simulator sim(*lm.model, lm.inputs, o);
  for (int k = 0; k < 20; ++k) sim.doStep(5e-3);
  const Simulator::Snapshot snap = sim.save();
  auto branch = [&](std::vector<State>& out) {
    sim.setInput("pedal", 0.4);
    for (int k = 0; k < 10; ++k) {
      sim.doStep(5e-3);
      out.push_back(sim.state());
    }
  };
  std::vector<State> first, second;
  branch(first);
  sim.restore(snap);
  EXPECT_EQ(sim.input("pedal"), 1.0);
  EXPECT_EQ(sim.time(), snap.state.t);
  branch(second);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t k = 0; k < first.size(); ++k) {
    EXPECT_EQ(first[k].t, second[k].t);
    EXPECT_TRUE(first[k].q == second[k].q) << k;
    EXPECT_TRUE(first[k].v == second[k].v) << k;
    EXPECT_TRUE(first[k].z == second[k].z) << k;
    EXPECT_EQ(first[k].modes, second[k].modes);
  }
}

TEST(Simulator, UnknownNamesAndBadValuesAreNamed) {
  LoadedModel lm = loadModelFile(pushedBoxFile());
  Simulator sim(*lm.model, lm.inputs);
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([&] { sim.setInput("forse", 1.0); }), "input 'forse': does not exist (the model's inputs: force)");
  EXPECT_EQ(message([&] { sim.setInput("force", NAN); }), "input 'force': value must be finite, got nan");
  EXPECT_EQ(message([&] { sim.output("box.speed"); }), "output 'box.speed': is not a channel of the model (see `odyn info MODEL`)");
  EXPECT_EQ(message([&] { sim.doStep(0.0); }), "doStep: the step must be positive and finite, got 0.000000");
}

// The start is prepared with the inputs' given initial values (an FMU's importer sets them
// before initialisation ends), and reset() returns to them.
TEST(Simulator, StartsWithTheGivenInitialInputs) {
  LoadedModel lm = loadModelFile(pushedBoxFile());
  SimulatorOptions o;
  o.initialInputs["force"] = 5.0;
  Simulator sim(*lm.model, lm.inputs, o);
  EXPECT_EQ(sim.input("force"), 5.0);
  sim.setInput("force", 1.0);
  sim.doStep(0.1);
  sim.reset();
  EXPECT_EQ(sim.input("force"), 5.0);
  EXPECT_EQ(sim.time(), 0.0);
  o.initialInputs = {{"forse", 1.0}};
  EXPECT_THROW(Simulator(*lm.model, lm.inputs, o), ModelError);
}
