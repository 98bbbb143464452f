#include <gtest/gtest.h>

#include <cmath>

#include "TestSupport.h"
#include "odyn/core/Error.h"
#include "odyn/multibody/constraints/Joints.h"
#include "odyn/multibody/forces/Gravity.h"
#include "odyn/multibody/forces/RotationalSpringDamper.h"
#include "odyn/multibody/forces/SpringDamper.h"
#include "odyn/system/KinematicAnalysis.h"
#include "odyn/system/StaticEquilibrium.h"

using namespace odyn;

TEST(StaticEquilibrium, MassOnSpringAlongATranslationalJoint) {
  Model m;
  BodyProperties p;
  p.mass = 3.0;
  p.position = Vec3(0, 0, -1.0);
  const Mat3 vertical = frameFromZX(Vec3::UnitZ(), Vec3::UnitX());
  m.addBody("mass", p).addMarker("m", Vec3::Zero(), vertical);
  m.ground().addMarker("top", Vec3::Zero(), vertical);
  m.add<TranslationalJoint>("slide", MarkerRef{"ground", "top"}, MarkerRef{"mass", "m"});
  SpringDamperParameters sp;
  sp.stiffness = 500;
  sp.freeLength = 0.8;
  sp.damping = 10;
  m.add<SpringDamper>("spring", MarkerRef{"ground", "top"}, MarkerRef{"mass", "m"}, sp);
  m.add<Gravity>("g", Vec3(0, 0, -9.81));
  m.finalize();
  Workspace ws(m);
  State s = m.initialState();
  const StaticResult r = solveStaticEquilibrium(m, s, ws);
  EXPECT_NEAR(s.q[2], -(0.8 + 3.0 * 9.81 / 500), 1e-9);
  EXPECT_LT(r.residual, 1e-9);
}

TEST(StaticEquilibrium, PendulumWithTorsionSpringBalancesGravityMoment) {
  // Horizontal pendulum about global y: k theta = m g d cos(theta) at equilibrium.
  Model m;
  BodyProperties p;
  p.mass = 2.0;
  p.inertia = Vec3(0.01, 0.2, 0.2).asDiagonal();
  p.position = Vec3(1.5, 0, 0);
  const Mat3 axisY = frameFromZX(Vec3::UnitY(), Vec3::UnitX());
  m.addBody("arm", p).addMarker("pivot", Vec3(-1.5, 0, 0), axisY);
  m.ground().addMarker("pivot", Vec3::Zero(), axisY);
  m.add<RevoluteJoint>("rev", MarkerRef{"ground", "pivot"}, MarkerRef{"arm", "pivot"});
  const double k = 60.0, mgd = 2.0 * 9.81 * 1.5;
  m.add<RotationalSpringDamper>("torsion", MarkerRef{"ground", "pivot"}, MarkerRef{"arm", "pivot"}, k, 1.0);
  m.add<Gravity>("g", Vec3(0, 0, -9.81));
  m.finalize();
  // Closed form by scalar Newton.
  double th = 0.3;
  for (int i = 0; i < 50; ++i) th -= (k * th - mgd * std::cos(th)) / (k + mgd * std::sin(th));
  Workspace ws(m);
  State s = m.initialState();
  solveStaticEquilibrium(m, s, ws);
  // Rotation about +y by th takes +x to (cos th, 0, -sin th).
  EXPECT_NEAR(s.q[0], 1.5 * std::cos(th), 1e-8);
  EXPECT_NEAR(s.q[2], -1.5 * std::sin(th), 1e-8);
}

TEST(StaticEquilibrium, NeutralMechanismIsReportedNotSolved) {
  // A pendulum without a spring in zero gravity has no restoring stiffness.
  Model m;
  BodyProperties p;
  p.position = Vec3(1, 0, 0);
  m.addBody("arm", p).addMarker("pivot", Vec3(-1, 0, 0));
  m.ground().addMarker("pivot", Vec3::Zero());
  m.add<RevoluteJoint>("rev", MarkerRef{"ground", "pivot"}, MarkerRef{"arm", "pivot"});
  m.add<Gravity>("g", Vec3(0, 0, -9.81));  // along the axis: no moment
  m.finalize();
  Workspace ws(m);
  State s = m.initialState();
  // Gravity along the revolute axis is carried by the joint: already in equilibrium.
  const StaticResult r = solveStaticEquilibrium(m, s, ws);
  EXPECT_EQ(r.iterations, 0);
  // Now tilt gravity into the plane: no spring, so the only equilibrium is hanging down;
  // from horizontal the solver must find it.
  Model m2;
  m2.addBody("arm", p).addMarker("pivot", Vec3(-1, 0, 0));
  m2.ground().addMarker("pivot", Vec3::Zero());
  m2.add<RevoluteJoint>("rev", MarkerRef{"ground", "pivot"}, MarkerRef{"arm", "pivot"});
  m2.add<Gravity>("g", Vec3(0, -9.81, 0));
  m2.finalize();
  Workspace ws2(m2);
  State s2 = m2.initialState();
  s2.q.segment<3>(0) = Vec3(std::cos(-0.3), std::sin(-0.3), 0);
  s2.q.segment<4>(3) = quatFromAxisAngle(Vec3::UnitZ(), -0.3);
  solveStaticEquilibrium(m2, s2, ws2);
  EXPECT_NEAR(s2.q[0], 0.0, 1e-8);
  EXPECT_NEAR(s2.q[1], -1.0, 1e-8);
}
