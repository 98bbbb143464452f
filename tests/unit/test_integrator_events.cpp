// Events located by both integrators, and a failure that is reported, not hidden.
#include <gtest/gtest.h>

#include <cmath>

#include "TestSupport.h"
#include "odyn/core/Error.h"
#include "odyn/integrators/IdaIntegrator.h"
#include "odyn/integrators/PeceIntegrator.h"
#include "odyn/multibody/constraints/Drivers.h"
#include "odyn/multibody/constraints/Joints.h"
#include "odyn/multibody/forces/Gravity.h"

using namespace odyn;

namespace {

// A force that a mode switches on: an upward thrust of 2 m g on one body. It shows how a
// user element owns a discrete state that an event handler changes.
class SwitchedThrust final : public Force {
 public:
  SwitchedThrust(std::string name, MarkerRef at, double thrust)
      : Force(std::move(name)), ref_(std::move(at)), thrust_(thrust) {}
  std::string_view kind() const override { return "switched_thrust"; }
  int numModes() const override { return 1; }
  void resolveReferences(const ElementDirectory& m) override { marker_ = &m.resolveMarker(ref_, *this); }
  bool couplesAllBodies() const override { return false; }
  void addForces(const KinematicsView& kin, double, ForceAccumulator& acc) const override {
    if (kin.mode(modeOffset()) == 1) acc.addForceAtPoint(kin.of(*marker_->body), marker_->point, Vec3(0, 0, thrust_));
  }

 private:
  MarkerRef ref_;
  const Marker* marker_ = nullptr;
  double thrust_;
};

// g = z of the ball; the handler switches the thrust on.
class Touchdown final : public EventFunction {
 public:
  explicit Touchdown(int slot) : slot_(slot) {}
  std::string name() const override { return "touchdown"; }
  double value(const State& s, const DynamicSystem&) const override { return s.q[2]; }
  bool handle(State& s) override {
    s.modes[static_cast<std::size_t>(slot_)] = 1;
    return true;
  }

 private:
  int slot_;
};

struct Recorder final : OutputSink {
  std::vector<State> states;
  void output(const State& s, DynamicSystem&) override { states.push_back(s); }
};

std::unique_ptr<Integrator> makeIntegrator(int k, const IntegratorOptions& o) {
  if (k == 0) return std::make_unique<PeceIntegrator>(o);
  if (k == 1) return std::make_unique<IdaIntegrator>(o, LinearAlgebra::Dense);
  return std::make_unique<IdaIntegrator>(o, LinearAlgebra::Sparse);
}

}  // namespace

class IntegratorEvents : public ::testing::TestWithParam<int> {};

TEST_P(IntegratorEvents, LocatesAKnownRootAndContinuesWithTheChangedModel) {
  const double g = 9.81;
  Model m;
  BodyProperties p;
  p.mass = 2.0;
  p.position = Vec3(0, 0, 1.0);
  m.addBody("ball", p).addMarker("c", Vec3::Zero());
  m.add<Gravity>("gravity", Vec3(0, 0, -g));
  auto& thrust = m.add<SwitchedThrust>("thrust", MarkerRef{"ball", "c"}, 2 * 2.0 * g);
  m.finalize();
  DynamicSystem sys(m, LinearAlgebra::Sparse);
  State s = m.initialState();
  Touchdown ev(thrust.modeOffset());
  IntegratorOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-10;
  Recorder rec;
  // Ends before the ball, pushed back up, would cross z = 0 again (at t = 3 t*).
  const RunResult r = makeIntegrator(GetParam(), o)->run(sys, s, 1.2, 0.05, &rec, {&ev});
  ASSERT_TRUE(r.completed) << r.message;
  const double tStar = std::sqrt(2.0 / g);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_NEAR(r.events[0].t, tStar, 1e-10);
  EXPECT_EQ(s.modes[static_cast<std::size_t>(thrust.modeOffset())], 1);
  // After touchdown the net acceleration is +g: z = -g t* tau + g tau^2 / 2.
  const double tau = 1.2 - tStar;
  EXPECT_NEAR(s.q[2], -g * tStar * tau + 0.5 * g * tau * tau, 1e-8);
  EXPECT_NEAR(s.v[2], -g * tStar + g * tau, 1e-8);
  // Outputs before the event follow free fall.
  for (const State& x : rec.states)
    if (x.t < tStar - 1e-9) {
      EXPECT_NEAR(x.q[2], 1.0 - 0.5 * g * x.t * x.t, 1e-8) << x.t;
    }
}

TEST_P(IntegratorEvents, SingularConfigurationStopsWithADiagnosisAndKeepsResults) {
  // A four-bar whose crank, driven at 1 rad/s, cannot pass the toggle position where the
  // coupler and rocker fall in line (cos(theta) = 0.3, theta = 1.2661 rad).
  Model m;
  const Vec3 A(0, 0, 0), D(2, 0, 0);
  const double th0 = 0.5;
  const Vec3 B = 1.2 * Vec3(std::cos(th0), std::sin(th0), 0);
  // C on circles of radius 1 about B and D, elbow up.
  const Vec3 mid = 0.5 * (B + D), dir = (D - B).normalized();
  const double half = 0.5 * (D - B).norm(), hgt = std::sqrt(1.0 - half * half);
  const Vec3 C = mid + hgt * Vec3(-dir.y(), dir.x(), 0);
  auto link = [&](const char* n, const Vec3& P, const Vec3& Q) {
    BodyProperties bp;
    bp.position = 0.5 * (P + Q);
    bp.orientation = quatFromAxisAngle(Vec3::UnitZ(), std::atan2(Q.y() - P.y(), Q.x() - P.x()));
    Body& b = m.addBody(n, bp);
    b.addMarkerGlobal("p", P);
    b.addMarkerGlobal("q", Q);
  };
  link("crank", A, B);
  link("coupler", B, C);
  link("rocker", D, C);
  m.ground().addMarker("A", A);
  m.ground().addMarker("D", D);
  m.add<RevoluteJoint>("rA", MarkerRef{"ground", "A"}, MarkerRef{"crank", "p"});
  m.add<RevoluteJoint>("rB", MarkerRef{"crank", "q"}, MarkerRef{"coupler", "p"});
  m.add<RevoluteJoint>("rC", MarkerRef{"coupler", "q"}, MarkerRef{"rocker", "q"});
  m.add<RevoluteJoint>("rD", MarkerRef{"ground", "D"}, MarkerRef{"rocker", "p"});
  // The driver's angle is measured from the initial pose (the markers' frames coincide then).
  m.add<RotationDriver>("drive", MarkerRef{"ground", "A"}, MarkerRef{"crank", "p"}, linear(0.0, 1.0));
  m.finalize();
  DynamicSystem sys(m, LinearAlgebra::Sparse);
  State s = m.initialState();
  IntegratorOptions o;
  o.rtol = 1e-8;
  o.atol = 1e-8;
  Recorder rec;
  const RunResult r = makeIntegrator(GetParam(), o)->run(sys, s, 2.0, 0.01, &rec, {});
  const double tLimit = std::acos(0.3) - th0;
  EXPECT_FALSE(r.completed);
  EXPECT_LT(r.t, tLimit + 1e-6);
  EXPECT_GT(r.t, tLimit - 0.05) << r.message;
  EXPECT_NE(r.message.find("at t = "), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("singular configuration"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("has become dependent on the others"), std::string::npos) << r.message;
  // Every output before the failure is there and consistent.
  ASSERT_GE(rec.states.size(), static_cast<std::size_t>((tLimit - 0.05) / 0.01));
  for (std::size_t i = 0; i < rec.states.size(); ++i) EXPECT_NEAR(rec.states[i].t, 0.01 * i, 1e-9);
  EXPECT_EQ(s.t, r.t);
}

std::string integratorName(const ::testing::TestParamInfo<int>& i) {
  static const char* const names[] = {"pece", "ida_dense", "ida_sparse"};
  return names[i.param];
}
INSTANTIATE_TEST_SUITE_P(All, IntegratorEvents, ::testing::Values(0, 1, 2), integratorName);

