// Bad input: every error names the element and says what is wrong.
#include <gtest/gtest.h>

#include "odyn/core/Error.h"
#include "odyn/math/Rotation.h"
#include "odyn/multibody/constraints/Joints.h"
#include "odyn/multibody/forces/SpringDamper.h"
#include "odyn/system/Model.h"

using namespace odyn;

namespace {
std::string finalizeError(Model& m) {
  try {
    m.finalize();
  } catch (const ModelError& e) {
    return e.what();
  }
  return "(no error)";
}
BodyProperties unitBody() { return BodyProperties{}; }
}  // namespace

TEST(Validation, JointToMissingBody) {
  Model m;
  m.addBody("arm", unitBody()).addMarker("p", Vec3::Zero());
  m.add<RevoluteJoint>("hinge", MarkerRef{"arm", "p"}, MarkerRef{"chassis", "p"});
  EXPECT_EQ(finalizeError(m), "revolute 'hinge': refers to body 'chassis', which does not exist");
}

TEST(Validation, ForceToMissingMarker) {
  Model m;
  m.addBody("arm", unitBody()).addMarker("p", Vec3::Zero());
  m.ground().addMarker("o", Vec3::Zero());
  m.add<SpringDamper>("coil", MarkerRef{"ground", "o"}, MarkerRef{"arm", "top"}, SpringDamperParameters{});
  EXPECT_EQ(finalizeError(m),
            "spring_damper 'coil': refers to marker 'arm.top', but body 'arm' has no marker 'top'");
}

TEST(Validation, NonPositiveMass) {
  for (double mass : {0.0, -2.0}) {
    Model m;
    BodyProperties p;
    p.mass = mass;
    m.addBody("wheel", p);
    EXPECT_NE(finalizeError(m).find("body 'wheel': mass must be positive"), std::string::npos);
  }
}

TEST(Validation, InertiaNotSymmetric) {
  Model m;
  BodyProperties p;
  p.inertia(0, 1) = 0.1;
  m.addBody("wheel", p);
  EXPECT_EQ(finalizeError(m), "body 'wheel': inertia tensor is not symmetric");
}

TEST(Validation, InertiaNotPositiveDefinite) {
  Model m;
  BodyProperties p;
  p.inertia = Vec3(1, 1, -0.5).asDiagonal();
  m.addBody("wheel", p);
  EXPECT_NE(finalizeError(m).find("body 'wheel': inertia tensor is not positive definite"), std::string::npos);
}

TEST(Validation, InertiaViolatesTriangleInequality) {
  Model m;
  BodyProperties p;
  p.inertia = Vec3(1, 1, 2.5).asDiagonal();
  m.addBody("wheel", p);
  EXPECT_NE(finalizeError(m).find("violate the triangle inequality"), std::string::npos);
  EXPECT_NE(finalizeError(m).find("body 'wheel'"), std::string::npos);
}

TEST(Validation, ZeroQuaternion) {
  Model m;
  BodyProperties p;
  p.orientation = Quat::Zero();
  m.addBody("wheel", p);
  EXPECT_EQ(finalizeError(m), "body 'wheel': orientation quaternion is zero or not finite");
}

TEST(Validation, DuplicateNames) {
  Model m;
  m.addBody("arm", unitBody());
  try {
    m.addBody("arm", unitBody());
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()), "body 'arm': duplicate element name");
  }
  Body& b = *m.findBody("arm");
  b.addMarker("p", Vec3::Zero());
  EXPECT_THROW(b.addMarker("p", Vec3::Zero()), ModelError);
}

TEST(Validation, JointWithBothMarkersOnOneBody) {
  Model m;
  Body& b = m.addBody("arm", unitBody());
  b.addMarker("p", Vec3::Zero());
  b.addMarker("q", Vec3(1, 0, 0));
  m.add<SphericalJoint>("ball", MarkerRef{"arm", "p"}, MarkerRef{"arm", "q"});
  EXPECT_EQ(finalizeError(m), "spherical 'ball': both markers are on body 'arm'");
}

TEST(Validation, MarkerFrameMustBeARotation) {
  Model m;
  Body& b = m.addBody("arm", unitBody());
  Mat3 bad = Mat3::Identity();
  bad(2, 2) = -1;  // a reflection
  try {
    b.addMarker("p", Vec3::Zero(), bad);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("body 'arm': marker 'p': frame is not a proper rotation"), std::string::npos);
  }
}

TEST(Validation, NegativeDistanceAndSpring) {
  Model m;
  m.addBody("arm", unitBody()).addMarker("p", Vec3::Zero());
  m.ground().addMarker("o", Vec3::Zero());
  m.add<DistanceConstraint>("rod", MarkerRef{"ground", "o"}, MarkerRef{"arm", "p"}, -1.0);
  EXPECT_NE(finalizeError(m).find("distance 'rod': length must be positive"), std::string::npos);
  Model m2;
  m2.addBody("arm", unitBody()).addMarker("p", Vec3::Zero());
  m2.ground().addMarker("o", Vec3::Zero());
  SpringDamperParameters sp;
  sp.stiffness = -5;
  m2.add<SpringDamper>("coil", MarkerRef{"ground", "o"}, MarkerRef{"arm", "p"}, sp);
  EXPECT_EQ(finalizeError(m2), "spring_damper 'coil': stiffness must be >= 0 N/m");
}

TEST(Validation, MarkerReferenceSyntax) {
  EXPECT_EQ(MarkerRef::parse("chassis.hp1").body, "chassis");
  EXPECT_THROW(MarkerRef::parse("chassis"), std::invalid_argument);
  EXPECT_THROW(MarkerRef::parse("a.b.c"), std::invalid_argument);
}
