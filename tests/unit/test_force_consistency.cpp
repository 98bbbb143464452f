// Conservative force elements: the generalized force equals minus the gradient of the
// element's potential energy in the virtual displacements (delta r, delta pi').
#include <gtest/gtest.h>

#include "TestSupport.h"
#include "odyn/multibody/forces/Bushing.h"
#include "odyn/multibody/forces/Gravity.h"
#include "odyn/multibody/forces/PointLoads.h"
#include "odyn/multibody/forces/RotationalSpringDamper.h"
#include "odyn/multibody/forces/SpringDamper.h"
#include "odyn/vehicle/AntiRollBar.h"
#include "odyn/vehicle/Brake.h"
#include "odyn/multibody/constraints/Joints.h"

using namespace odyn;

namespace {

struct TwoBodies {
  Model m;
  TwoBodies(std::mt19937& rng) {
    BodyProperties p1, p2;
    p1.position = test::randomVec(rng);
    p1.orientation = test::randomQuat(rng);
    p1.inertia = Vec3(1, 2, 2.5).asDiagonal();
    p2.position = test::randomVec(rng);
    p2.orientation = test::randomQuat(rng);
    m.addBody("one", p1).addMarker("m", test::randomVec(rng, 0.5), test::randomFrame(rng));
    m.addBody("two", p2).addMarker("m", test::randomVec(rng, 0.5), test::randomFrame(rng));
  }
};

// Q at v = 0 minus the gyroscopic-free part, versus -dV/dx.
void expectConservative(Model& m) {
  m.finalize();
  Workspace ws(m);
  const Vec q = m.initialCoordinates();
  const Vec zero = Vec::Zero(m.numVelocities());
  updateKinematics(m, q, zero, ws);
  evaluateForces(m, 0.0, ws);
  const Vec Q = ws.Q;
  const double h = 1e-6;
  Vec grad(m.numVelocities());
  for (int k = 0; k < grad.size(); ++k) {
    Vec dx = Vec::Zero(grad.size());
    dx[k] = h;
    Vec qp = q, qm = q;
    incrementCoordinates(m, qp, dx);
    incrementCoordinates(m, qm, -dx);
    updateKinematics(m, qp, zero, ws);
    const double Vp = potentialEnergy(m, ws, 0);
    updateKinematics(m, qm, zero, ws);
    const double Vm = potentialEnergy(m, ws, 0);
    grad[k] = (Vp - Vm) / (2 * h);
  }
  EXPECT_LT(test::relErr(Q, -grad), 1e-7) << "Q  " << Q.transpose() << "\n-dV " << -grad.transpose();
  EXPECT_GT(Q.norm(), 1e-3);  // the case exercises a real load
}

}  // namespace

TEST(ForceConsistency, Gravity) {
  std::mt19937 rng(5);
  TwoBodies tb(rng);
  tb.m.add<Gravity>("g", Vec3(0.3, -1.0, -9.81));
  expectConservative(tb.m);
}

TEST(ForceConsistency, TranslationalSpring) {
  std::mt19937 rng(6);
  TwoBodies tb(rng);
  SpringDamperParameters p;
  p.stiffness = 120;
  p.freeLength = 0.3;
  tb.m.add<SpringDamper>("s", MarkerRef{"one", "m"}, MarkerRef{"two", "m"}, p);
  expectConservative(tb.m);
}

TEST(ForceConsistency, TranslationalSpringToGround) {
  std::mt19937 rng(7);
  TwoBodies tb(rng);
  tb.m.ground().addMarker("m", Vec3(0.2, 0.1, -0.3));
  SpringDamperParameters p;
  p.stiffness = 80;
  p.freeLength = 0.1;
  tb.m.add<SpringDamper>("s", MarkerRef{"ground", "m"}, MarkerRef{"two", "m"}, p);
  expectConservative(tb.m);
}

TEST(ForceConsistency, RotationalSpringWithRevoluteGeometry) {
  std::mt19937 rng(8);
  Model m;
  BodyProperties p1, p2;
  p1.orientation = test::randomQuat(rng);
  p2.position = Vec3(0.2, 0.1, 0.3);
  // Body two turned about marker one's h axis, as a revolute would allow (plus a small tilt,
  // which the element must still treat consistently).
  m.addBody("one", p1).addMarker("m", Vec3(0.1, 0, 0), Mat3::Identity());
  p2.orientation = quatMultiply(p1.orientation, quatFromAxisAngle(Vec3::UnitZ(), 0.8));
  m.addBody("two", p2).addMarker("m", Vec3::Zero(), Mat3::Identity());
  m.add<RotationalSpringDamper>("r", MarkerRef{"one", "m"}, MarkerRef{"two", "m"}, 35.0, 0.0, 0.1);
  // Only rotations about h are conservative for this element: check the h components.
  m.finalize();
  Workspace ws(m);
  const Vec q = m.initialCoordinates();
  const Vec zero = Vec::Zero(m.numVelocities());
  updateKinematics(m, q, zero, ws);
  evaluateForces(m, 0, ws);
  // Rotate body two about h (body-frame z of two, equal to one's) by +-h.
  const double h = 1e-6;
  Vec dx = Vec::Zero(12);
  dx[9 + 2] = h;
  Vec qp = q, qm = q;
  incrementCoordinates(m, qp, dx);
  incrementCoordinates(m, qm, -dx);
  updateKinematics(m, qp, zero, ws);
  const double Vp = potentialEnergy(m, ws, 0);
  updateKinematics(m, qm, zero, ws);
  const double Vm = potentialEnergy(m, ws, 0);
  updateKinematics(m, q, zero, ws);
  evaluateForces(m, 0, ws);
  EXPECT_NEAR(ws.Q[11], -(Vp - Vm) / (2 * h), 1e-6);
  EXPECT_NEAR(ws.Q[11], -35.0 * 0.7, 1e-9);
  EXPECT_NEAR(ws.Q[5] + ws.Q[11], 0.0, 1e-12);  // equal and opposite about the common axis
}

TEST(ForceConsistency, Bushing) {
  std::mt19937 rng(9);
  TwoBodies tb(rng);
  BushingParameters p;
  p.translationalStiffness = Vec3(100, 250, 40);
  p.rotationalStiffness = Vec3(30, 30, 30);  // isotropic: exactly conservative for any rotation
  tb.m.add<Bushing>("b", MarkerRef{"one", "m"}, MarkerRef{"two", "m"}, p);
  expectConservative(tb.m);
}

TEST(ForceConsistency, PointLoadsActWhereTheySay) {
  Model m;
  BodyProperties p;
  p.orientation = quatFromAxisAngle(Vec3::UnitZ(), 0.5);
  Body& b = m.addBody("b", p);
  b.addMarker("tip", Vec3(1, 0, 0));
  m.add<PointForce>("f", MarkerRef{"b", "tip"}, Vec3(0, 0, 1), constant(2.0));
  m.add<PointTorque>("t", MarkerRef{"b", "tip"}, Vec3(1, 0, 0), constant(3.0), LoadFrame::Marker);
  m.finalize();
  Workspace ws(m);
  updateKinematics(m, m.initialCoordinates(), Vec::Zero(6), ws);
  evaluateForces(m, 0, ws);
  EXPECT_LT((ws.Q.head<3>() - Vec3(0, 0, 2)).norm(), 1e-15);
  // Moment of the force about the CoM, body frame: (1,0,0) x A^T (0,0,2) = (0,-2,0); plus
  // the follower torque (3,0,0) in the marker (= body) frame.
  EXPECT_LT((ws.Q.tail<3>() - Vec3(3, -2, 0)).norm(), 1e-14);
}

// Two bodies on a line, separating (rebound) or closing (compression) at 0.2 m/s: the
// bilinear damper's tension is c_reb Ldot or c_comp Ldot well away from the blend.
TEST(ForceConsistency, BilinearDamperUsesReboundAndCompressionRates) {
  for (double rate : {0.2, -0.2}) {
    Model m;
    BodyProperties a, b;
    b.position = Vec3(0, 0, 0.5);
    b.velocity = Vec3(0, 0, rate);
    m.addBody("one", a).addMarker("m", Vec3::Zero());
    m.addBody("two", b).addMarker("m", Vec3::Zero());
    SpringDamperParameters p;
    p.damping = 3000;
    p.compressionDamping = 1300;
    m.add<SpringDamper>("d", MarkerRef{"one", "m"}, MarkerRef{"two", "m"}, p);
    m.finalize();
    Workspace ws(m);
    updateKinematics(m, m.initialCoordinates(), m.initialVelocities(), ws);
    evaluateForces(m, 0, ws);
    const double c = rate > 0 ? 3000 : 1300;
    // Tension pulls the markers together: on body two it acts towards body one (-z).
    EXPECT_NEAR(ws.Q[6 + 2], -c * rate, 1e-9 * c) << rate;
    EXPECT_NEAR(ws.Q[2], c * rate, 1e-9 * c) << rate;
  }
}

// The brake opposes the relative spin with its full capacity above the smoothing speed, and
// the reaction goes on the carrier.
TEST(ForceConsistency, BrakeOpposesTheRelativeSpin) {
  Model m;
  BodyProperties carrier, wheel;
  wheel.angularVelocity = Vec3(0, 20, 0);
  const Mat3 axisY = frameFromZX(Vec3::UnitY(), Vec3::UnitX());
  m.addBody("spindle", carrier).addMarker("hub", Vec3::Zero(), axisY);
  m.addBody("wheel", wheel).addMarker("hub", Vec3::Zero(), axisY);
  m.add<Brake>("b", MarkerRef{"spindle", "hub"}, MarkerRef{"wheel", "hub"}, constant(900.0));
  m.finalize();
  Workspace ws(m);
  updateKinematics(m, m.initialCoordinates(), m.initialVelocities(), ws);
  evaluateForces(m, 0, ws);
  EXPECT_NEAR(ws.Q[6 + 4], -900 * std::tanh(20 / 0.5), 1e-9);
  EXPECT_NEAR(ws.Q[4], 900 * std::tanh(20 / 0.5), 1e-9);
}

// The anti-roll bar between two random links through a random chassis is the gradient of
// 1/2 k Delta^2 (no net force on the chassis: its moment comes from its own rotation).
TEST(ForceConsistency, AntiRollBar) {
  std::mt19937 rng(21);
  TwoBodies tb(rng);
  BodyProperties chassis;
  chassis.position = test::randomVec(rng);
  chassis.orientation = test::randomQuat(rng);
  tb.m.addBody("chassis", chassis).addMarker("mount", test::randomVec(rng, 0.5), test::randomFrame(rng));
  AntiRollBarParameters p;
  p.stiffness = 2.0e4;
  p.restOffset = 0.05;  // loaded in this pose
  tb.m.add<AntiRollBar>("arb", MarkerRef{"chassis", "mount"}, MarkerRef{"one", "m"}, MarkerRef{"two", "m"}, p);
  expectConservative(tb.m);
}

// Its twist rate is the time derivative of its twist (central differences along random
// velocities), and the damper's force is c times it.
TEST(ForceConsistency, AntiRollBarTwistRateIsTheTwistsDerivative) {
  std::mt19937 rng(22);
  TwoBodies tb(rng);
  BodyProperties chassis;
  chassis.position = test::randomVec(rng);
  chassis.orientation = test::randomQuat(rng);
  tb.m.addBody("chassis", chassis).addMarker("mount", test::randomVec(rng, 0.5), test::randomFrame(rng));
  AntiRollBarParameters p;
  p.stiffness = 0;
  p.damping = 700;
  const AntiRollBar& arb = tb.m.add<AntiRollBar>("arb", MarkerRef{"chassis", "mount"}, MarkerRef{"one", "m"}, MarkerRef{"two", "m"}, p);
  tb.m.finalize();
  Workspace ws(tb.m);
  const Vec q = tb.m.initialCoordinates();
  Vec v(tb.m.numVelocities());
  for (int k = 0; k < v.size(); ++k) v[k] = std::uniform_real_distribution<double>(-1, 1)(rng);
  const double h = 1e-6;
  const auto twistAt = [&](double dt) {
    Vec qq = q;
    incrementCoordinates(tb.m, qq, v * dt);
    updateKinematics(tb.m, qq, Vec::Zero(v.size()), ws);
    return arb.channelValue(KinematicsView(ws.kin, ws.modes), 0, 0);
  };
  const double fd = (twistAt(h) - twistAt(-h)) / (2 * h);
  updateKinematics(tb.m, q, v, ws);
  const KinematicsView kin(ws.kin, ws.modes);
  EXPECT_NEAR(arb.channelValue(kin, 0, 1), fd, 1e-7 * std::max(1.0, std::abs(fd)));
  EXPECT_GT(std::abs(fd), 1e-2);
  EXPECT_NEAR(arb.channelValue(kin, 0, 2), 700 * fd, 1e-4 * std::max(1.0, std::abs(700 * fd)));
}
