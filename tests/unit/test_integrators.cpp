// Integrators against published reference solutions (docs/references.md): Andrews'
// squeezing mechanism, the SUNDIALS/Haug slider-crank, the IFToMM A01 pendulum; plus error
// control, constraint drift, events and failure reporting.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "TestSupport.h"
#include "odyn/integrators/IdaIntegrator.h"
#include "odyn/integrators/PeceIntegrator.h"
#include "odyn/models/ReferenceModels.h"
#include "odyn/system/Evaluation.h"

using namespace odyn;

namespace {

struct Recorder final : OutputSink {
  std::vector<State> states;
  void output(const State& s, DynamicSystem&) override { states.push_back(s); }
};

enum class Kind { Pece, IdaDense, IdaSparse };

std::unique_ptr<Integrator> make(Kind k, const IntegratorOptions& o) {
  switch (k) {
    case Kind::Pece: return std::make_unique<PeceIntegrator>(o);
    case Kind::IdaDense: return std::make_unique<IdaIntegrator>(o, LinearAlgebra::Dense);
    case Kind::IdaSparse: return std::make_unique<IdaIntegrator>(o, LinearAlgebra::Sparse);
  }
  return nullptr;
}

const char* kindName(Kind k) {
  static const char* const n[] = {"pece", "ida_dense", "ida_sparse"};
  return n[static_cast<int>(k)];
}

double bodyAngle(const Model& m, const State& s, const char* body) {
  const Mat3 A = rotationMatrix(s.q.segment<4>(m.findBody(body)->coordinateOffset() + 3));
  return std::atan2(A(1, 0), A(0, 0));
}

// Closed-form A01 reference, x0 = +1 (references.md).
struct PendulumRef { double t, x, y; };
const PendulumRef kPendulumRef[] = {
    {0.5, 0.391048791550546, -0.920369948785192}, {1, -0.986291751131875, -0.165010853125541},
    {2, 0.793566195343322, -0.608483930443792},   {5, 0.942305435043757, -0.334754338414001},
    {9.99, 0.316436469913031, -0.948613704575777}, {10, 0.275087462576117, -0.961419205099125}};

double pendulumError(Kind kind, double rtol, IntegratorStats* stats = nullptr, double* drift = nullptr) {
  auto model = models::simplePendulum(1.0);
  DynamicSystem sys(*model, LinearAlgebra::Sparse);
  State s = model->initialState();
  Recorder rec;
  IntegratorOptions o;
  o.rtol = rtol;
  o.atol = rtol;
  auto integ = make(kind, o);
  const RunResult r = integ->run(sys, s, 10.0, 0.01, &rec, {});
  EXPECT_TRUE(r.completed) << r.message;
  double worst = 0;
  for (const auto& ref : kPendulumRef) {
    const State* hit = nullptr;
    for (const auto& st : rec.states)
      if (std::abs(st.t - ref.t) < 1e-9) hit = &st;
    EXPECT_NE(hit, nullptr) << "no output at t = " << ref.t;
    if (!hit) continue;
    worst = std::max({worst, std::abs(hit->q[0] - ref.x), std::abs(hit->q[1] - ref.y)});
  }
  if (drift) {
    *drift = 0;
    for (const auto& st : rec.states) {
      const double E = kineticEnergy(*model, st.v) + 9.81 * st.q[1];
      *drift = std::max(*drift, std::abs(E - 0.0));
    }
  }
  if (stats) *stats = r.stats;
  return worst;
}

}  // namespace

class Integrators : public ::testing::TestWithParam<Kind> {};

TEST_P(Integrators, SimplePendulumMatchesEllipticSolution) {
  IntegratorStats st;
  double drift = 0;
  const double err = pendulumError(GetParam(), 1e-10, &st, &drift);
  EXPECT_LT(err, 1e-7);
  // Energy (zero at release) stays within 1e-7 of m g L = 9.81 J over 10 s (four periods).
  EXPECT_LT(drift, 1e-7 * 9.81);
  // The partitioned PECE projects onto the constraints; IDA satisfies them to its Newton
  // tolerance (reported, bounded here at 1e-8).
  const double bound = GetParam() == Kind::Pece ? 1e-10 : 1e-8;
  EXPECT_LT(st.maxPositionViolation, bound);
  EXPECT_LT(st.maxVelocityViolation, bound);
  RecordProperty("steps", std::to_string(st.steps));
  RecordProperty("max_position_violation", std::to_string(st.maxPositionViolation));
  RecordProperty("max_velocity_violation", std::to_string(st.maxVelocityViolation));
}

TEST_P(Integrators, ErrorFallsWithTolerance) {
  // Global error on the pendulum over rtol 1e-4 .. 1e-10: it must fall, and stay within a
  // modest multiple of the tolerance (tolerance proportionality).
  double prev = INFINITY;
  double worstRatio = 0;
  std::vector<double> errs;
  for (double rtol : {1e-4, 1e-6, 1e-8, 1e-10}) {
    const double e = pendulumError(GetParam(), rtol);
    errs.push_back(e);
    EXPECT_LT(e, prev) << "rtol " << rtol;
    prev = e;
    worstRatio = std::max(worstRatio, e / rtol);
  }
  const double slope = std::log10(errs.front() / errs.back()) / 6.0;
  EXPECT_GT(slope, 0.7) << "error should fall roughly in proportion to rtol";
  EXPECT_LT(worstRatio, 1e3);
  RecordProperty("slope", std::to_string(slope));
  RecordProperty("worst_error_over_rtol", std::to_string(worstRatio));
}

TEST_P(Integrators, AndrewsSqueezerReachesPublishedSolution) {
  auto model = models::andrewsMechanism();
  DynamicSystem sys(*model, LinearAlgebra::Sparse);
  State s = model->initialState();
  Recorder rec;
  IntegratorOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-10;
  auto integ = make(GetParam(), o);
  const RunResult r = integ->run(sys, s, 0.03, 1e-5, &rec, {});
  ASSERT_TRUE(r.completed) << r.message;
  const Model& m = *model;
  const State& e = rec.states.back();
  ASSERT_NEAR(e.t, 0.03, 1e-15);
  const double p[7] = {bodyAngle(m, e, "b1"), bodyAngle(m, e, "b2"), bodyAngle(m, e, "b3"),
                       bodyAngle(m, e, "b4"), bodyAngle(m, e, "b5"), bodyAngle(m, e, "b6"),
                       bodyAngle(m, e, "b7")};
  const double ang[7] = {p[0], p[1] - p[0], p[2], p[3] - p[4], p[4], p[5] - p[6], p[6]};
  const double ref[7] = {0.1581077119629904e+2, -0.1575637105984298e+2, 0.4082224013073101e-1,
                         -0.5347301163226948e+0, 0.5244099658805304e+0, 0.5347301163226948e+0,
                         0.1048080741042263e+1};
  for (int k = 0; k < 7; ++k)
    EXPECT_LT(std::abs(wrapToPi(ang[k] - ref[k])), 1e-7 * std::abs(ref[k])) << "angle " << k;
  // Energy balance T + V - E0 - mom (beta - beta0) = 0, beta unwrapped along the outputs.
  Workspace& ws = sys.workspace();
  double beta = models::andrewsInitialAngles()[0], prevAngle = beta;
  double worst = 0, E0 = 0;
  for (std::size_t i = 0; i < rec.states.size(); ++i) {
    const State& st = rec.states[i];
    const double a = bodyAngle(m, st, "b1");
    beta += wrapToPi(a - prevAngle);
    prevAngle = a;
    updateKinematics(m, st.q, st.v, ws);
    const double E = kineticEnergy(m, st.v) + potentialEnergy(m, ws, st.t);
    if (i == 0) E0 = E;
    worst = std::max(worst, std::abs(E - E0 - 0.033 * (beta - models::andrewsInitialAngles()[0])));
  }
  EXPECT_NEAR(beta, ref[0], 1e-7 * ref[0]);
  EXPECT_LT(worst, 1e-8);
  const double bound = GetParam() == Kind::Pece ? 1e-10 : 1e-8;
  EXPECT_LT(r.stats.maxPositionViolation, bound);
  EXPECT_LT(r.stats.maxVelocityViolation, bound);
  RecordProperty("steps", std::to_string(r.stats.steps));
  RecordProperty("evaluations", std::to_string(r.stats.functionEvaluations));
  RecordProperty("wall_s", std::to_string(r.wallSeconds));
}

TEST_P(Integrators, HaugSliderCrankMatchesSundialsOutput) {
  auto model = models::haugSliderCrank();
  DynamicSystem sys(*model, LinearAlgebra::Dense);
  State s = model->initialState();
  Recorder rec;
  IntegratorOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-10;
  auto integ = make(GetParam(), o);
  const RunResult r = integ->run(sys, s, 10.0, 0.005, &rec, {});
  ASSERT_TRUE(r.completed) << r.message;
  const Model& m = *model;
  // idasSlCrank_dns.out (5 significant digits): t, q (crank angle), x, p (rod angle).
  const double table[][4] = {
      {0.40, 1.5299e+00, 8.8672e-01, -5.2312e-01}, {0.80, 1.4072e+00, 9.5128e-01, -5.1591e-01},
      {1.20, 1.2039e+00, 1.0638e+00, -4.8559e-01}, {1.60, 9.2524e-01, 1.2176e+00, -4.1084e-01},
      {2.00, 5.7904e-01, 1.3803e+00, -2.7714e-01}, {2.40, 1.7783e-01, 1.4882e+00, -8.8565e-02},
      {2.80, -2.4460e-01, 1.4778e+00, 1.2138e-01}, {3.20, -6.3618e-01, 1.3570e+00, 3.0161e-01},
      {3.60, -9.6169e-01, 1.1981e+00, 4.2254e-01}, {4.00, -1.2064e+00, 1.0623e+00, 4.8609e-01},
      {4.40, -1.3632e+00, 9.7518e-01, 5.1125e-01}, {4.80, -1.4300e+00, 9.3903e-01, 5.1789e-01},
      {5.20, -1.4081e+00, 9.5081e-01, 5.1599e-01}, {5.60, -1.2995e+00, 1.0103e+00, 5.0261e-01},
      {6.00, -1.1080e+00, 1.1176e+00, 4.6386e-01}, {6.40, -8.4049e-01, 1.2616e+00, 3.8168e-01},
      {6.80, -5.0621e-01, 1.4075e+00, 2.4487e-01}, {7.20, -1.2091e-01, 1.4945e+00, 6.0346e-02},
      {7.60, 2.7894e-01, 1.4712e+00, -1.3811e-01}, {8.00, 6.4422e-01, 1.3536e+00, -3.0500e-01},
      {8.40, 9.4289e-01, 1.2082e+00, -4.1657e-01}, {8.80, 1.1604e+00, 1.0882e+00, -4.7630e-01},
      {9.20, 1.2895e+00, 1.0159e+00, -5.0105e-01}, {9.60, 1.3276e+00, 9.9477e-01, -5.0669e-01},
      {10.00, 1.2757e+00, 1.0236e+00, -4.9881e-01}};
  // A crank angle beyond pi wraps; compare on the circle.
  double qUnwrapped = std::numbers::pi / 2, prev = qUnwrapped;
  std::size_t row = 0;
  double G = 0;
  for (std::size_t i = 0; i < rec.states.size(); ++i) {
    const State& st = rec.states[i];
    const double qa = bodyAngle(m, st, "crank");
    qUnwrapped += wrapToPi(qa - prev);
    prev = qa;
    // G = integral of the kinetic energy (Simpson on the 0.005 s outputs).
    if (i > 0 && i % 2 == 0) {
      auto T = [&](std::size_t j) { return kineticEnergy(m, rec.states[j].v); };
      G += 0.005 / 3 * (T(i - 2) + 4 * T(i - 1) + T(i));
    }
    if (row < std::size(table) && std::abs(st.t - table[row][0]) < 1e-9) {
      const double x = st.q[m.findBody("rod")->coordinateOffset()];
      const double pr = bodyAngle(m, st, "rod");
      auto digits = [](double v, double ref) { return std::abs(v - ref) <= 0.5e-4 * std::abs(ref) + 1e-12; };
      EXPECT_TRUE(digits(qUnwrapped, table[row][1])) << "t=" << st.t << " q=" << qUnwrapped;
      EXPECT_TRUE(digits(x, table[row][2])) << "t=" << st.t << " x=" << x;
      EXPECT_TRUE(digits(pr, table[row][3])) << "t=" << st.t << " p=" << pr;
      if (std::abs(st.t - 10.0) < 1e-9) {
        // Higher-accuracy values from an independent index-1 integration (references.md).
        EXPECT_NEAR(qUnwrapped, 1.2756758487, 1e-8);
        EXPECT_NEAR(x, 1.0235785590, 1e-8);
        EXPECT_NEAR(pr, -0.4988130492, 1e-8);
      }
      ++row;
    }
  }
  EXPECT_EQ(row, std::size(table));
  EXPECT_NEAR(G, 3.33660679948, 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Both, Integrators,
                         ::testing::Values(Kind::Pece, Kind::IdaDense, Kind::IdaSparse),
                         [](const ::testing::TestParamInfo<Kind>& i) { return std::string(kindName(i.param)); });
