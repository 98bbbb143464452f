// Eq. 9: powertrain rows tied to body velocities, solved in one system. A shaft (J_s) driven
// by a constant torque T is tied through a final drive (ratio n, efficiency e) to two wheel
// bodies spinning on revolutes (J_w each about the axle):
//   J_s w_s' = T - lambda,  J_w phi'' = e (n/2) lambda,  w_s = n phi'
//   => phi'' = e n T / (2 J_w + e n^2 J_s),  lambda = T - J_s n phi''.
#include <gtest/gtest.h>

#include <cmath>

#include "odyn/integrators/IdaIntegrator.h"
#include "odyn/integrators/PeceIntegrator.h"
#include "odyn/math/Rotation.h"
#include "odyn/multibody/constraints/Joints.h"
#include "odyn/powertrain/WheelDrive.h"

using namespace odyn;

namespace {
struct Recorder final : OutputSink {
  std::vector<State> states;
  std::vector<double> torque;
  const WheelFinalDrive* fd = nullptr;
  void output(const State& s, DynamicSystem& sys) override {
    states.push_back(s);
    Vec vdot, lam, zdot, lamPt;
    sys.rates(s.t, s.q, s.v, s.z, vdot, lam, zdot, lamPt);
    torque.push_back(lamPt[fd->rowIndex(0)]);
  }
};

// Two Table 1 wheels (J_w = 0.91 about the axle) on revolutes to ground, "left" and "right".
std::unique_ptr<Model> wheelsOnAxles() {
  auto m = std::make_unique<Model>();
  const Mat3 axisY = frameFromZX(Vec3::UnitY(), Vec3::UnitX());
  for (int k = 0; k < 2; ++k) {
    BodyProperties p;
    p.mass = 19.2;
    p.inertia = Vec3(0.517, 0.91, 0.517).asDiagonal();
    p.position = Vec3(0, k == 0 ? 0.73 : -0.73, 0.32);
    const std::string n = k == 0 ? "left" : "right";
    m->addBody(n, p).addMarker("hub", Vec3::Zero(), axisY);
    m->ground().addMarker(n, p.position, axisY);
    m->add<RevoluteJoint>("axle_" + n, MarkerRef{"ground", n}, MarkerRef{n, "hub"});
  }
  return m;
}

// The integrator of the test parameter: 0 PECE, 1 IDA.
std::unique_ptr<Integrator> integratorFor(int which, double tolerance) {
  IntegratorOptions o;
  o.rtol = o.atol = tolerance;
  if (which == 0) return std::make_unique<PeceIntegrator>(o);
  return std::make_unique<IdaIntegrator>(o);
}

std::unique_ptr<Model> drivenWheels(double e, const WheelFinalDrive** fd) {
  auto m = wheelsOnAxles();
  m->add<Shaft>("shaft", 0.3);
  m->add<TorqueSource>("motor", "shaft", constant(40.0));
  *fd = &m->add<WheelFinalDrive>("final_drive", "shaft", "", DrivenWheel{{"left", "hub"}, {"ground", "left"}, ""},
                                 DrivenWheel{{"right", "hub"}, {"ground", "right"}, ""}, 3.611, e);
  m->finalize();
  return m;
}
}  // namespace

class Coupling : public ::testing::TestWithParam<int> {};

TEST_P(Coupling, FinalDriveTiedToWheelBodiesMatchesClosedForm) {
  for (double e : {1.0, 0.97}) {
    const WheelFinalDrive* fd = nullptr;
    auto m = drivenWheels(e, &fd);
    DynamicSystem sys(*m, LinearAlgebra::Sparse);
    ASSERT_TRUE(sys.coupled());
    State s = m->initialState();
    auto integ = integratorFor(GetParam(), 1e-10);
    Recorder rec;
    rec.fd = fd;
    const RunResult r = integ->run(sys, s, 2.0, 0.1, &rec, {});
    ASSERT_TRUE(r.completed) << r.message;
    const double n = 3.611, T = 40.0, Js = 0.3, Jw = 0.91;
    const double acc = e * n * T / (2 * Jw + e * n * n * Js);
    const int iw = m->findBody("left")->velocityOffset() + 4;  // omega'_y of the left wheel
    const int is = findPowertrainElement(*m, "shaft")->stateIndex(0);
    for (std::size_t k = 0; k < rec.states.size(); ++k) {
      const State& x = rec.states[k];
      EXPECT_NEAR(x.v[iw], acc * x.t, 1e-8 * std::max(1.0, acc * x.t)) << "e " << e << " t " << x.t;
      EXPECT_NEAR(x.z[is], n * acc * x.t, 1e-7 * std::max(1.0, acc * x.t)) << x.t;  // shaft speed
      EXPECT_NEAR(rec.torque[k], T - Js * n * acc, 1e-8) << x.t;
    }
    // The tie holds: w_s = (n/2)(phi'_L + phi'_R).
    const State& last = rec.states.back();
    const int ir = m->findBody("right")->velocityOffset() + 4;
    EXPECT_NEAR(last.z[is], 0.5 * n * (last.v[iw] + last.v[ir]), 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Both, Coupling, ::testing::Values(0, 1), [](const ::testing::TestParamInfo<int>& i) {
  return std::string(i.param == 0 ? "pece" : "ida");
});

// Coupling (a): the shaft (J_d) driven by T drives the two wheels through compliant
// half-shafts (k each, no damping). With theta the twist,
//   J_d w_d' = T - 2 k theta,  2 J_w phi'' = 2 k theta,  theta' = w_d - phi'
//   => theta'' + Omega^2 theta = T / J_d,  Omega^2 = k (2 / J_d + 1 / J_w),
//   theta(t) = T / (J_d Omega^2) (1 - cos Omega t),
// and the mean motion accelerates at T / (J_d + 2 J_w). The work T int w_d equals the
// kinetic energy plus the shafts' spring energy.
namespace {
std::unique_ptr<Model> compliantWheels(double k, double c) {
  auto m = wheelsOnAxles();
  m->add<Shaft>("differential", 0.3);
  m->add<TorqueSource>("motor", "differential", constant(40.0));
  m->add<HalfShafts>("half_shafts", "differential", "", DrivenWheel{{"left", "hub"}, {"ground", "left"}, ""},
                     DrivenWheel{{"right", "hub"}, {"ground", "right"}, ""}, k, c);
  m->finalize();
  return m;
}

struct StateRecorder final : OutputSink {
  std::vector<State> states;
  void output(const State& s, DynamicSystem&) override { states.push_back(s); }
};
}  // namespace

TEST_P(Coupling, CompliantHalfShaftsMatchTheTwoInertiaOscillator) {
  const double k = 2000.0, T = 40.0, Jd = 0.3, Jw = 0.91;
  auto m = compliantWheels(k, 0.0);
  DynamicSystem sys(*m, LinearAlgebra::Sparse);
  EXPECT_FALSE(sys.coupled());  // no rows tie the powertrain to the bodies: loads only
  EXPECT_TRUE(sys.powertrain().loadsBodies());
  State s = m->initialState();
  auto integ = integratorFor(GetParam(), 1e-10);
  StateRecorder rec;
  const RunResult r = integ->run(sys, s, 0.5, 0.01, &rec, {});
  ASSERT_TRUE(r.completed) << r.message;
  const double Om = std::sqrt(k * (2 / Jd + 1 / Jw));
  const auto* hs = findPowertrainElement(*m, "half_shafts");
  const int ith = hs->stateIndex(0), id = findPowertrainElement(*m, "differential")->stateIndex(0);
  const int iw = m->findBody("left")->velocityOffset() + 4;
  const double work = findPowertrainElement(*m, "motor")->stateIndex(0);
  double worst = 0;
  for (const State& x : rec.states) {
    const double th = T / (Jd * Om * Om) * (1 - std::cos(Om * x.t));
    worst = std::max(worst, std::abs(x.z[ith] - th));
    // Mean motion: (J_d w_d + 2 J_w phi') = T t.
    EXPECT_NEAR(Jd * x.z[id] + 2 * Jw * x.v[iw], T * x.t, 1e-7) << x.t;
    const double kinetic = 0.5 * Jd * x.z[id] * x.z[id] + Jw * x.v[iw] * x.v[iw];
    EXPECT_NEAR(kinetic + k * x.z[ith] * x.z[ith], x.z[static_cast<int>(work)], 1e-6 * std::max(1.0, kinetic)) << x.t;
  }
  // Global error after ten periods at rtol 1e-10: BDF (IDA) carries more phase error than the
  // high-order Adams method.
  EXPECT_LT(worst, (GetParam() == 0 ? 1e-7 : 1e-6) * T / (Jd * Om * Om));
}

// With damping the shafts dissipate 2 c (w_d - phi')^2, integrated as the element's loss:
// work = kinetic + spring energy + loss, and the twist settles on T J_w / (k (J_d + 2 J_w)),
// the value that accelerates the wheels with the shaft.
TEST_P(Coupling, DampedHalfShaftsBalanceTheirLoss) {
  const double k = 2000.0, c = 15.0, T = 40.0, Jd = 0.3, Jw = 0.91;
  auto m = compliantWheels(k, c);
  DynamicSystem sys(*m, LinearAlgebra::Sparse);
  State s = m->initialState();
  auto integ = integratorFor(GetParam(), 1e-10);
  const RunResult r = integ->run(sys, s, 2.0, 2.0, nullptr, {});
  ASSERT_TRUE(r.completed) << r.message;
  const auto* hs = findPowertrainElement(*m, "half_shafts");
  const int ith = hs->stateIndex(0), iloss = hs->stateIndex(1), id = findPowertrainElement(*m, "differential")->stateIndex(0);
  const int iw = m->findBody("left")->velocityOffset() + 4;
  const double work = s.z[findPowertrainElement(*m, "motor")->stateIndex(0)];
  const double kinetic = 0.5 * Jd * s.z[id] * s.z[id] + Jw * s.v[iw] * s.v[iw];
  EXPECT_GT(s.z[iloss], 1e-3);
  EXPECT_NEAR(kinetic + k * s.z[ith] * s.z[ith] + s.z[iloss], work, 1e-7 * work);
  // Steady twist: the wheels (2 J_w) take T 2 J_w / (J_d + 2 J_w) through the two shafts.
  EXPECT_NEAR(s.z[ith], T * Jw / (k * (Jd + 2 * Jw)), 1e-6 * T * Jw / (k * (Jd + 2 * Jw)));
}
