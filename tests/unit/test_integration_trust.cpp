// Runs are right or loudly wrong (issue 10): the parallel-crank chain through its singular
// positions against an independent minimal-coordinate solution, output-interval
// independence, non-finite values stopped with the element named, step control that sees
// the inputs' breakpoints.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <memory>
#include <numbers>

#include "odyn/core/Error.h"
#include "odyn/integrators/IdaIntegrator.h"
#include "odyn/io/ModelFile.h"
#include "odyn/integrators/PeceIntegrator.h"
#include "odyn/math/Rotation.h"
#include "odyn/models/ReferenceModels.h"
#include "odyn/system/KinematicAnalysis.h"

using namespace odyn;

namespace {

struct Recorder final : OutputSink {
  std::vector<State> states;
  void output(const State& s, DynamicSystem&) override { states.push_back(s); }
};

// "pece" or "ida" (sparse) at rtol = atol = tol.
std::unique_ptr<Integrator> integratorNamed(const std::string& which, double tol) {
  IntegratorOptions o;
  o.rtol = o.atol = tol;
  if (which == "pece") return std::make_unique<PeceIntegrator>(o);
  return std::make_unique<IdaIntegrator>(o, LinearAlgebra::Sparse);
}

// A model file of the repository run with one integrator, every output recorded.
struct FileRun {
  LoadedModel lm;
  RunResult result;
  Recorder rec;
};
std::unique_ptr<FileRun> runFile(const std::string& relativePath, const std::string& which, double tEnd, double dt) {
  auto run = std::make_unique<FileRun>();
  run->lm = loadModelFile(std::string(ODYN_SOURCE_DIR) + "/" + relativePath);
  DynamicSystem sys(*run->lm.model, LinearAlgebra::Sparse);
  State s = run->lm.model->initialState();
  run->result = integratorNamed(which, 1e-8)->run(sys, s, tEnd, dt, &run->rec, {});
  return run;
}

// The chain's minimal-coordinate ODE (ReferenceModels.h), integrated by classical RK4 at a
// step of 1e-4 s: independent of everything in odyn. Returns theta at the requested times.
struct CrankReference {
  int n;
  double theta0 = std::numbers::pi / 2, omega0 = -1.0, g = 9.81;
  std::vector<double> thetaAt(const std::vector<double>& times) const {
    const double M = (n + 1) / 3.0 + n, G = g * ((n + 1) / 2.0 + n);
    auto acc = [&](double th) { return -G * std::cos(th) / M; };
    std::vector<double> out;
    double t = 0, th = theta0, w = omega0;
    const double h = 1e-4;
    for (double target : times) {
      while (t < target - 1e-12) {
        const double hh = std::min(h, target - t);
        const double k1t = w, k1w = acc(th);
        const double k2t = w + 0.5 * hh * k1w, k2w = acc(th + 0.5 * hh * k1t);
        const double k3t = w + 0.5 * hh * k2w, k3w = acc(th + 0.5 * hh * k2t);
        const double k4t = w + hh * k3w, k4w = acc(th + hh * k3t);
        th += hh / 6 * (k1t + 2 * k2t + 2 * k3t + k4t);
        w += hh / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
        t += hh;
      }
      out.push_back(th);
    }
    return out;
  }
};

// Kinetic plus gravitational energy of a model's bodies (gravity 9.81 along -y).
double mechanicalEnergy(const Model& m, const State& s) {
  double E = 0;
  for (const auto& b : m.bodies()) {
    if (b->isGround()) continue;
    const Vec3 r = s.q.segment<3>(b->coordinateOffset());
    const Vec3 rd = s.v.segment<3>(b->velocityOffset()), w = s.v.segment<3>(b->velocityOffset() + 3);
    E += 0.5 * b->mass() * rd.squaredNorm() + 0.5 * w.dot(b->inertia() * w) + b->mass() * 9.81 * r.y();
  }
  return E;
}

// The first crank's tip (the first coupler's pin), global.
Vec3 crankTip(const Model& m, const State& s) {
  const Body& b = *m.findBody("crank0");
  const Vec3 r = s.q.segment<3>(b.coordinateOffset());
  const Mat3 A = rotationMatrix(s.q.segment<4>(b.coordinateOffset() + 3).normalized());
  return r + A * Vec3(0.5, 0, 0);
}

struct ChainRun {
  RunResult result;
  double maxTipError = 0, maxEnergyDrift = 0;
  std::vector<State> states;
};

ChainRun runChain(int n, Integrator& integ, double tEnd, double dt) {
  auto model = models::parallelCrankChain(n);
  DynamicSystem sys(*model, LinearAlgebra::Sparse);
  State s = model->initialState();
  Recorder rec;
  ChainRun run;
  run.result = integ.run(sys, s, tEnd, dt, &rec, {});
  std::vector<double> times;
  for (const State& st : rec.states) times.push_back(st.t);
  const auto theta = CrankReference{n}.thetaAt(times);
  const double E0 = mechanicalEnergy(*model, rec.states.front());
  for (std::size_t k = 0; k < rec.states.size(); ++k) {
    const Vec3 ref(std::cos(theta[k]), std::sin(theta[k]), 0);
    run.maxTipError = std::max(run.maxTipError, (crankTip(*model, rec.states[k]) - ref).norm());
    run.maxEnergyDrift = std::max(run.maxEnergyDrift, std::abs(mechanicalEnergy(*model, rec.states[k]) - E0) / std::abs(E0));
  }
  run.states = std::move(rec.states);
  return run;
}

}  // namespace

// The reference itself: energy of the minimal-coordinate solution is conserved, and the
// chain's initial state has the energy the closed form says.
TEST(ParallelCrankChain, ReferenceAndModelAgreeAtStart) {
  auto model = models::parallelCrankChain(2);
  const State s = model->initialState();
  // T = ((n+1)/3 + n) w^2 / 2 = (1 + 2) / 2 = 1.5; V = g ((n+1)/2 + n) sin(theta) = 9.81 * 3.5.
  EXPECT_NEAR(mechanicalEnergy(*model, s), 1.5 + 9.81 * 3.5, 1e-12);
  EXPECT_NEAR((crankTip(*model, s) - Vec3(0, 1, 0)).norm(), 0.0, 1e-14);
}

// The in-test RK4 reference (h = 1e-4 s) against SciPy's DOP853 at rtol = atol = 1e-12,
// stored by tools/crank_chain_reference.py in tests/data/crank_chain_reference.csv: two
// integrators of different families, written independently, agree on theta over 20 s.
TEST(ParallelCrankChain, ReferenceAgreesWithTheStoredDop853Solution) {
  std::ifstream f(std::string(ODYN_SOURCE_DIR) + "/tests/data/crank_chain_reference.csv");
  ASSERT_TRUE(f.good());
  std::vector<double> times, th2, th10;
  for (std::string line; std::getline(f, line);) {
    if (line.empty() || line[0] == '#' || line[0] == 't') continue;
    std::istringstream is(line);
    double t, a, wa, b, wb;
    char c;
    is >> t >> c >> a >> c >> wa >> c >> b >> c >> wb;
    times.push_back(t);
    th2.push_back(a);
    th10.push_back(b);
  }
  ASSERT_EQ(times.size(), 2001u);
  const auto rk2 = CrankReference{2}.thetaAt(times), rk10 = CrankReference{10}.thetaAt(times);
  double worst = 0;
  for (std::size_t k = 0; k < times.size(); ++k)
    worst = std::max({worst, std::abs(rk2[k] - th2[k]), std::abs(rk10[k] - th10[k])});
  // RK4's global error at h = 1e-4 s over 20 s is about 1e-9 rad (measured 1.2e-9); the
  // runs below are held to 1e-3 m, so a reference good to 1e-8 rad is five orders tighter.
  EXPECT_LT(worst, 1e-8) << "RK4 and DOP853 differ by " << worst << " rad";
}

// Issue 10, reproducer 1: PECE ran through a turning point of the independent coordinate and
// finished "completed" with an 8.6 J energy jump (rtol 1e-8) because the re-partition gate
// compared |det G_u| with a tiny baseline taken near a singular pose.
// At PECE's default tolerance (defaultTolerance("pece"), 1e-9) and at the shipped car's 1e-8.
TEST(ParallelCrankChain, PeceThroughSingularPositionsN2) {
  for (double rtol : {1e-8, defaultTolerance("pece")}) {
    IntegratorOptions o;
    o.rtol = rtol;
    o.atol = rtol;
    PeceIntegrator pece(o);
    const ChainRun run = runChain(2, pece, 20.0, 0.01);
    ASSERT_TRUE(run.result.completed) << run.result.message;
    EXPECT_LT(run.maxTipError, 1e-3) << "rtol " << rtol << ", " << run.result.stats.steps << " steps, "
                                     << run.result.stats.repartitions << " re-partitions";
    EXPECT_LT(run.maxEnergyDrift, 1e-4) << "rtol " << rtol;
  }
}

// Through 26 singular crossings the error falls as the tolerance tightens, and at a
// tolerance tight enough to land a step within 1e-8 of the singular pose the run either
// stays on the reference or stops naming the singular configuration: it never completes
// off the reference. (Measured errors: docs/integrators.md.)
TEST(ParallelCrankChain, PeceErrorFallsWithToleranceAndNeverSilentlyOff) {
  std::vector<double> errors;
  for (double rtol : {1e-4, 1e-6, 1e-8, 1e-10}) {
    IntegratorOptions o;
    o.rtol = o.atol = rtol;
    PeceIntegrator pece(o);
    const ChainRun run = runChain(2, pece, 20.0, 0.01);
    std::printf("rtol %.0e: %s, tip error %.3e m, energy drift %.3e, steps %ld, re-partitions %ld, warnings %ld\n", rtol,
                run.result.completed ? "completed" : run.result.message.c_str(), run.maxTipError, run.maxEnergyDrift,
                run.result.stats.steps, run.result.stats.repartitions, run.result.warningCount);
    if (run.result.completed) {
      errors.push_back(run.maxTipError);
      if (rtol <= 1e-8) {
        EXPECT_LT(run.maxTipError, 1e-3) << "rtol " << rtol;
      }
    } else {
      EXPECT_NE(run.result.message.find("singular configuration"), std::string::npos) << run.result.message;
      EXPECT_LE(rtol, 1e-10) << "only a tolerance tighter than the default may stop at a singular pose";
    }
  }
  ASSERT_GE(errors.size(), 3u);
  for (std::size_t k = 1; k < errors.size(); ++k) EXPECT_LT(errors[k], errors[k - 1]);
}

TEST(ParallelCrankChain, PeceThroughSingularPositionsN10) {
  IntegratorOptions o;
  o.rtol = o.atol = defaultTolerance("pece");
  PeceIntegrator pece(o);
  const ChainRun run = runChain(10, pece, 20.0, 0.01);
  ASSERT_TRUE(run.result.completed) << run.result.message;
  EXPECT_LT(run.maxTipError, 1e-3);
  EXPECT_LT(run.maxEnergyDrift, 1e-4);
}

// Issue 10, reproducer 2: writing an output point must not change the integration. The same
// run with outputs every 0.1, 0.01 and 0.001 s takes the same steps and agrees bitwise at
// the common output times.
TEST(OutputIndependence, PeceSameStepsAndBitwiseStates) {
  std::vector<ChainRun> runs;
  // Binary fractions, so that common output times are bitwise the same.
  for (double dt : {1.0 / 8, 1.0 / 64, 1.0 / 512}) {
    IntegratorOptions o;
    o.rtol = o.atol = 1e-8;
    PeceIntegrator pece(o);
    runs.push_back(runChain(2, pece, 14.0, dt));
    ASSERT_TRUE(runs.back().result.completed) << runs.back().result.message;
  }
  for (std::size_t r = 1; r < runs.size(); ++r) {
    EXPECT_EQ(runs[r].result.stats.steps, runs[0].result.stats.steps);
    EXPECT_EQ(runs[r].result.stats.repartitions, runs[0].result.stats.repartitions);
    const std::size_t stride = r == 1 ? 8 : 64;
    ASSERT_EQ(runs[r].states.size(), (runs[0].states.size() - 1) * stride + 1);
    for (std::size_t k = 0; k < runs[0].states.size(); ++k) {
      const State& a = runs[0].states[k];
      const State& b = runs[r].states[k * stride];
      ASSERT_EQ(a.t, b.t);
      ASSERT_TRUE(a.q == b.q) << "t = " << a.t;
      ASSERT_TRUE(a.v == b.v) << "t = " << a.t;
    }
  }
}

TEST(OutputIndependence, IdaSameStepsAndBitwiseStates) {
  std::vector<RunResult> results;
  std::vector<std::vector<State>> states;
  for (double dt : {1.0 / 8, 1.0 / 64, 1.0 / 512}) {
    auto model = models::andrewsMechanism();
    DynamicSystem sys(*model, LinearAlgebra::Sparse);
    State s = model->initialState();
    Recorder rec;
    IntegratorOptions o;
    o.rtol = o.atol = 1e-7;
    IdaIntegrator ida(o, LinearAlgebra::Sparse);
    results.push_back(ida.run(sys, s, 0.03125, dt / 32, &rec, {}));
    ASSERT_TRUE(results.back().completed) << results.back().message;
    states.push_back(std::move(rec.states));
  }
  for (std::size_t r = 1; r < results.size(); ++r) {
    EXPECT_EQ(results[r].stats.steps, results[0].stats.steps);
    const std::size_t stride = r == 1 ? 8 : 64;
    for (std::size_t k = 0; k < states[0].size(); ++k) {
      ASSERT_TRUE(states[0][k].q == states[r][k * stride].q) << "t = " << states[0][k].t;
    }
  }
}

namespace {

// The quarter car of models/quarter_car_bump.yaml as a linear 2-DOF ODE with the bump in
// closed form, integrated by classical RK4 at 1e-5 s: independent of odyn. Returns the
// sprung mass's displacement from rest at time tEnd.
double quarterCarBodyDisplacement(double tEnd) {
  const double ms = 300, mu = 40, ks = 2e4, cs = 1500, kt = 2e5;
  const double pi = std::numbers::pi;
  auto road = [&](double t) { return (t > 1.0 && t < 1.05) ? 0.5 * 0.03 * (1 - std::cos(2 * pi * (t - 1.0) / 0.05)) : 0.0; };
  using S = std::array<double, 4>;  // zs, zu, vs, vu
  auto f = [&](double t, const S& y) {
    const double fs = ks * (y[0] - y[1]) + cs * (y[2] - y[3]);
    return S{y[2], y[3], -fs / ms, (fs - kt * (y[1] - road(t))) / mu};
  };
  S y{0, 0, 0, 0};
  const double h = 1e-5;
  const long n = std::lround(tEnd / h);
  for (long i = 0; i < n; ++i) {
    const double t = i * h;
    const S k1 = f(t, y);
    S y2, y3, y4;
    for (int j = 0; j < 4; ++j) y2[j] = y[j] + 0.5 * h * k1[j];
    const S k2 = f(t + 0.5 * h, y2);
    for (int j = 0; j < 4; ++j) y3[j] = y[j] + 0.5 * h * k2[j];
    const S k3 = f(t + 0.5 * h, y3);
    for (int j = 0; j < 4; ++j) y4[j] = y[j] + h * k3[j];
    const S k4 = f(t + h, y4);
    for (int j = 0; j < 4; ++j) y[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
  }
  return y[0];
}

}  // namespace

// Issue 10, reproducer 5: a 50 ms bump with output every 0.1 s was stepped over (PECE took a
// 3 s step, IDA ended with max |Phi| = 0.05 m; both "completed"). The time functions now
// declare their features and both integrators stop at them and step through them.
TEST(ShortInputs, QuarterCarBumpIsSeenByBothIntegrators) {
  const double reference = quarterCarBodyDisplacement(1.1);
  ASSERT_GT(std::abs(reference), 1e-3);  // the bump moves the body by millimetres
  for (const char* which : {"pece", "ida"}) {
    const auto run = runFile("models/quarter_car_bump.yaml", which, 3.0, 0.1);
    const LoadedModel& lm = run->lm;
    const RunResult& r = run->result;
    const Recorder& rec = run->rec;
    ASSERT_EQ(lm.model->inputFeatures().size(), 1u);
    ASSERT_TRUE(r.completed) << which << ": " << r.message;
    const Body& body = *lm.model->findBody("body");
    const State* at = nullptr;
    for (const State& st : rec.states)
      if (std::abs(st.t - 1.1) < 1e-12) at = &st;
    ASSERT_NE(at, nullptr);
    const double z = at->q[body.coordinateOffset() + 2] - 0.8;
    EXPECT_NEAR(z, reference, 0.05 * std::abs(reference)) << which;
    EXPECT_LT(r.stats.maxPositionViolation, 1e-6) << which;
  }
}

// Issue 10, reproducer 6: no hang, ever. A model that would need ~1e9 steps stops after the
// watchdog's first window with a message that says why, keeping the rows written.
TEST(Watchdog, StopsAStallingModelWithinItsWindow) {
  for (const char* which : {"pece", "ida"}) {
    const auto run = runFile("tests/data/stalling_stiff_oscillator.yaml", which, 10.0, 1e-6);
    const RunResult& r = run->result;
    const Recorder& rec = run->rec;
    const double maxSteps = IntegratorOptions{}.maxSteps;
    if (r.completed) {  // an implicit integrator may legitimately get through: then it must be right
      EXPECT_LT(r.stats.steps, maxSteps) << which;
      continue;
    }
    EXPECT_NE(r.message.find("no progress"), std::string::npos) << which << ": " << r.message;
    EXPECT_LE(r.stats.steps, 3 * ProgressWatchdog::kWindow) << which;
    EXPECT_GE(rec.states.size(), 2u) << which << ": the rows before the stop are kept";
  }
}

TEST(Watchdog, WallClockLimitStopsTheRun) {
  auto model = models::parallelCrankChain(10);
  DynamicSystem sys(*model, LinearAlgebra::Sparse);
  State s = model->initialState();
  Recorder rec;
  IntegratorOptions o;
  o.rtol = o.atol = 1e-10;
  o.maxWallSeconds = 0.2;
  PeceIntegrator pece(o);
  const RunResult r = pece.run(sys, s, 1e4, 0.01, &rec, {});
  ASSERT_FALSE(r.completed);
  EXPECT_NE(r.message.find("wall-clock limit of 0.2 s"), std::string::npos) << r.message;
  EXPECT_LT(r.wallSeconds, 0.2 + 5.0);  // stopped at the first step past the limit
  EXPECT_FALSE(rec.states.empty());
}

// The watchdog's rule on its own: a window of steps whose rate would need more steps than
// the limit to reach the end is a stall; a normal rate is not.
TEST(Watchdog, ProjectsTheStepsToTheEnd) {
  ProgressWatchdog ok(0.0, 20.0, 0.0, 10'000'000);
  EXPECT_EQ(ok.check(1.0, ProgressWatchdog::kWindow), "");          // 2e-4 s a step: 1e5 more
  ProgressWatchdog stalled(0.0, 20.0, 0.0, 10'000'000);
  EXPECT_NE(stalled.check(2e-4, ProgressWatchdog::kWindow).find("no progress"), std::string::npos);  // 4e-8 s a step
}

// IDA does not pass the chain's singular positions yet (its Newton iteration matrix is itself
// singular there); it must stop loudly with the equation named, never complete off the
// reference.
// IDA's Newton iteration cannot converge at a dead-centre position (the multipliers are not
// determined there); the pass is handed to coordinate partitioning and IDA resumes after it.
// Both linear algebras, output intervals of 0.01 and 1 s (the pass starts at the last output
// written; 0.001 s and 0.1 s measured too: docs/integrators.md): every singular position passed, right, and each pass in the summary.
TEST(ParallelCrankChain, IdaThroughSingularPositionsN2) {
#ifdef ODYN_SANITIZED
  // Under the sanitizers: the first pass (at 2.65 s), sparse only; release runs the whole.
  const double tEnd = 3.0;
  const int minPasses = 1;
#else
  const double tEnd = 20.0;
  // Twelve horizontal crossings in 20 s; IDA passes some by itself, how many depends on the
  // rows kept (the order-independent rank analysis left dense IDA 2 handoffs where it had 3).
  // Right answers are asserted below; this asserts that the handoff is exercised.
  const int minPasses = 2;
#endif
  for (LinearAlgebra la : {LinearAlgebra::Sparse, LinearAlgebra::Dense}) {
    for (double dt : {0.01, 1.0}) {
      if (la == LinearAlgebra::Dense && dt > 0.01) continue;  // the same passes, slower
#ifdef ODYN_SANITIZED
      if (la == LinearAlgebra::Dense || dt > 0.01) continue;
#endif
      IntegratorOptions o;
      o.rtol = o.atol = 1e-8;
      IdaIntegrator ida(o, la);
      const ChainRun run = runChain(2, ida, tEnd, dt);
      const char* name = la == LinearAlgebra::Sparse ? "sparse" : "dense";
      std::printf("ida %s, dt %g: %s, tip error %.3e m, energy drift %.2e, %ld passes\n", name, dt,
                  run.result.message.c_str(), run.maxTipError, run.maxEnergyDrift, run.result.rowSwitchCount);
      ASSERT_TRUE(run.result.completed) << name << " dt " << dt << ": " << run.result.message;
      EXPECT_LT(run.maxTipError, 1e-3) << name << " dt " << dt;
      EXPECT_LT(run.maxEnergyDrift, 1e-4) << name << " dt " << dt;
      int passes = 0;
      for (const auto& w : run.result.rowSwitches)
        if (w.find("singular configuration") != std::string::npos && w.find("passed by coordinate partitioning") != std::string::npos) ++passes;
      EXPECT_GE(passes, minPasses) << name << " dt " << dt;
    }
  }
}

// N = 10 (21 bodies): IDA sparse through every singular position of 20 s.
TEST(ParallelCrankChain, IdaThroughSingularPositionsN10) {
#ifdef ODYN_SANITIZED
  GTEST_SKIP() << "20 s of the 21-body chain with IDA takes minutes under the sanitizers";
#endif
  IntegratorOptions o;
  o.rtol = o.atol = 1e-8;
  IdaIntegrator ida(o, LinearAlgebra::Sparse);
  const ChainRun run = runChain(10, ida, 20.0, 0.01);
  std::printf("ida sparse N = 10: %s, tip error %.3e m, energy drift %.2e\n", run.result.message.c_str(),
              run.maxTipError, run.maxEnergyDrift);
  ASSERT_TRUE(run.result.completed) << run.result.message;
  EXPECT_LT(run.maxTipError, 1e-3);
  EXPECT_LT(run.maxEnergyDrift, 1e-4);
}

// Issue 18: rows dropped as redundant at the start were never checked again. A dropped row
// that is in fact inconsistent stops the run with the equation named (both integrators).
TEST(RedundantRows, AnInconsistentDroppedRowStopsTheRunNamingIt) {
  for (const char* file : {"locked_by_redundant_rows.yaml", "driver_along_revolute_axis.yaml"}) {
    for (const char* which : {"pece", "ida"}) {
      const auto run = runFile(std::string("tests/data/") + file, which, 1.0, 0.01);
      const RunResult& r = run->result;
      EXPECT_FALSE(r.completed) << file << " " << which;
      EXPECT_NE(r.message.find("the constraints are violated"), std::string::npos) << file << " " << which << ": " << r.message;
      EXPECT_NE(r.message.find("dropped as redundant"), std::string::npos) << file << " " << which << ": " << r.message;
      // Checked at every output (IDA) or step (PECE): stopped within an output interval or two
      // (without the check: 1 m and 7.95 m).
      EXPECT_LT(r.stats.maxPositionViolation, 0.05) << file << " " << which << ": stopped early";
    }
  }
}

namespace {

// Records the state and the largest joint reaction force at every output.
struct ReactionRecorder final : OutputSink {
  std::vector<State> states;
  std::vector<double> maxReaction;
  void output(const State& s, DynamicSystem& sys) override {
    states.push_back(s);
    Vec vdot, lambdaActive;
    sys.accelerations(s.t, s.q, s.v, vdot, lambdaActive);
    const Workspace& ws = sys.workspace();
    Vec lambda = Vec::Zero(sys.model().numEquations());
    for (int r = 0; r < lambda.size(); ++r)
      if (ws.reducedRow[static_cast<std::size_t>(r)] >= 0) lambda[r] = lambdaActive[ws.reducedRow[static_cast<std::size_t>(r)]];
    lambda = minimumNormMultipliers(sys.model(), ws, lambda);
    double worst = 0;
    for (const JointReaction& j : computeReactions(sys.model(), ws, lambda)) worst = std::max(worst, j.forceGlobal.norm());
    maxReaction.push_back(worst);
  }
};

}  // namespace

// Issue 10, reproducer 4: an overconstrained loop that moves (the Bennett linkage, Gruebler
// -2, mobility 1). The redundant rows chosen at the start stop being redundant during the
// motion; a run must conserve energy and keep its reactions continuous, or stop loudly.
TEST(Overconstrained, BennettLinkageSwingsConservingEnergy) {
  for (double theta1 : {0.4, 1.2})
  for (const char* which : {"pece", "ida"}) {
    auto model = models::bennettLinkage(theta1);
    DynamicSystem sys(*model, LinearAlgebra::Sparse);
    State s = model->initialState();
    const DofReport rep = sys.selectIndependentRows(0.0, s.q);
    ASSERT_EQ(rep.dof, 1);
    ASSERT_EQ(rep.gruebler, -2);
    ReactionRecorder rec;
    const RunResult r = integratorNamed(which, 1e-8)->run(sys, s, 10.0, 0.01, &rec, {});
    std::printf("bennett theta1 %.1f %s: %s, %ld steps, %ld repartitions, max |Phi| %.2e\n", theta1, which,
                r.completed ? "completed" : r.message.c_str(), r.stats.steps, r.stats.repartitions, r.stats.maxPositionViolation);
    ASSERT_TRUE(r.completed) << which << ": " << r.message;
    // Energy with gravity along -z (mechanicalEnergy() of the chain takes -y).
    auto energy = [&](const State& st) {
      double E = 0;
      for (const auto& body : model->bodies()) {
        if (body->isGround()) continue;
        const Vec3 rd = st.v.segment<3>(body->velocityOffset()), w = st.v.segment<3>(body->velocityOffset() + 3);
        E += 0.5 * body->mass() * rd.squaredNorm() + 0.5 * w.dot(body->inertia() * w) +
             body->mass() * 9.81 * st.q[body->coordinateOffset() + 2];
      }
      return E;
    };
    const double E0 = energy(rec.states.front());
    const int z2 = model->findBody("link2")->coordinateOffset() + 2;
    double drift = 0, range = 0;
    for (const State& st : rec.states) {
      drift = std::max(drift, std::abs(energy(st) - E0));
      range = std::max(range, std::abs(st.q[z2] - rec.states.front().q[z2]));
    }
    std::printf("  range of link2 z %.3f m, energy drift %.2e J, max reaction %.1f N, %ld row switches%s%s\n", range, drift,
                *std::max_element(rec.maxReaction.begin(), rec.maxReaction.end()), r.rowSwitchCount,
                r.rowSwitches.empty() ? "" : ", first ", r.rowSwitches.empty() ? "" : r.rowSwitches.front().c_str());
    // From 0.4 rad the rows dropped at the start stop being redundant. Before: PECE's
    // reactions jumped to 9114 N (now the minimum-norm reactions, continuous), IDA stopped
    // at 5.82 s (now it chooses the rows anew there and goes on; the switch is listed).
    if (theta1 < 1 && std::string(which) == "ida") {
      EXPECT_GT(r.rowSwitchCount, 0) << which;
    }
    EXPECT_GT(range, 0.05) << which << ": it moved";
    EXPECT_LT(drift, 1e-6 * 9.81 * 3) << which;
    for (std::size_t k = 1; k < rec.maxReaction.size(); ++k) {
      double before = 0;
      for (std::size_t i = 0; i < k; ++i) before = std::max(before, rec.maxReaction[i]);
      EXPECT_LT(rec.maxReaction[k], 10 * before + 1.0) << which << " at t = " << rec.states[k].t;
    }
  }
}

// The redundant rows of a loop that moves: a four-bar on a turntable yawing at 1 rad/s. The
// revolute position row first dropped (along the hinge axis, global x) becomes independent a
// quarter turn later while its neighbour along y becomes the redundant one; PECE keeps rows
// that are well conditioned by choosing them anew where a fresh choice is clearly better
// (the handling car turning through 90 deg of yaw failed on minimum-norm solves before).
// Each switch must come between 45 and 90 deg past the last axis alignment (the hysteresis
// holds the old choice up to twice the conditioning), alternating y, x, y.
TEST(RowsOfAMovingLoop, FollowTheLoopThroughThreeQuarterTurnsOfYaw) {
  LoadedModel lm = loadModelFile(std::string(ODYN_SOURCE_DIR) + "/tests/data/yawing_four_bar.yaml");
  IntegratorOptions o;
  o.rtol = o.atol = 1e-8;
  DynamicSystem sys(*lm.model, LinearAlgebra::Sparse);
  State s = lm.model->initialState();
  const RunResult r = PeceIntegrator(o).run(sys, s, 5.0, 0.1, nullptr, {});
  ASSERT_TRUE(r.completed) << r.message;
  EXPECT_EQ(r.stats.singularSolves, 0);
  EXPECT_LT(r.stats.maxPositionViolation, 1e-9);
  ASSERT_EQ(r.rowSwitches.size(), 3u);
  const char* axis[] = {"spherical y of rD", "spherical x of rD", "spherical y of rD"};
  for (int k = 0; k < 3; ++k) {
    const std::string& w = r.rowSwitches[static_cast<std::size_t>(k)];
    EXPECT_NE(w.find(axis[k]), std::string::npos) << w;
    const double t = std::stod(w.substr(w.find("t = ") + 4));  // yaw = t (rad)
    const double past = t - k * std::numbers::pi / 2;
    EXPECT_GT(past, std::numbers::pi / 4) << w;
    EXPECT_LT(past, std::numbers::pi / 2) << w;
  }
}
