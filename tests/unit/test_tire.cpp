// The Magic Formula tire against the properties vehicle.md section 4 computed independently
// for the 205/60R15 set (scaled to mu = 0.85), and the tire element's contact kinematics.
#include <gtest/gtest.h>

#include <cmath>

#include "odyn/math/Rotation.h"
#include "odyn/system/Evaluation.h"
#include "odyn/vehicle/Tire.h"

using namespace odyn;

TEST(MagicFormula, SlipStiffnessesAndPeakFrictionMatchVehicleMd) {
  const auto c = pacejka2006_205_60R15(0.85);
  // Rear (2737 N) and front (4281 N) static loads; vehicle.md gives 3 significant digits.
  EXPECT_NEAR(longitudinalSlipStiffness(c, 2737) / 54.6e3, 1.0, 5e-3);
  EXPECT_NEAR(longitudinalSlipStiffness(c, 4281) / 93.6e3, 1.0, 5e-3);
  EXPECT_NEAR(std::abs(corneringStiffness(c, 2737)) / 34.8e3, 1.0, 5e-3);
  EXPECT_NEAR(std::abs(corneringStiffness(c, 4281)) / 48.0e3, 1.0, 5e-3);
  for (auto [Fz, mu] : {std::pair{2737.0, 0.858}, std::pair{4281.0, 0.848}}) {
    double best = 0, kBest = 0;
    for (double k = 0; k < 0.4; k += 1e-4) {
      const double fx = magicFormula(c, Fz, k, 0.0).Fx / Fz;
      if (fx > best) { best = fx; kBest = k; }
    }
    EXPECT_NEAR(best, mu, 1.5e-3) << Fz;
    EXPECT_GT(kBest, 0.09);
    EXPECT_LT(kBest, 0.12);
  }
  // At FNOMIN the friction scaling gives peak mu = 0.85 exactly (the D factor).
  double peak = 0;
  for (double k = 0; k < 0.4; k += 1e-5) peak = std::max(peak, magicFormula(c, 4000, k, 0.0, 0.0).Fx / 4000);
  EXPECT_NEAR(peak, 0.85, 1e-6);
}

TEST(MagicFormula, CombinedSlipReducesBothForcesAndSignsAreRestoring) {
  const auto c = pacejka2006_205_60R15(0.85);
  const SlipForces pureX = magicFormula(c, 4000, 0.05, 0.0, 0.0), pureY = magicFormula(c, 4000, 0.0, 0.05, 0.0);
  const SlipForces both = magicFormula(c, 4000, 0.05, 0.05, 0.0);
  EXPECT_GT(pureX.Fx, 0);          // driving slip pushes forward
  EXPECT_LT(pureY.Fy, 0);          // sliding to the left (alpha > 0) is resisted to the right
  EXPECT_LT(both.Fx, pureX.Fx);
  EXPECT_LT(std::abs(both.Fy), std::abs(pureY.Fy));
  // Friction ellipse: the combined force never exceeds the peak friction by much.
  EXPECT_LT(std::hypot(both.Fx, both.Fy), 0.9 * 4000);
  EXPECT_EQ(magicFormula(c, 0.0, 0.1, 0.1).Fx, 0.0);  // no load, no force
}

namespace {
struct WheelOnRoad {
  Model m;
  const Tire* tire;
  WheelOnRoad(double height, const Vec3& v, const Vec3& omega) {
    BodyProperties p;
    p.mass = 19.2;
    p.inertia = Vec3(0.517, 0.91, 0.517).asDiagonal();
    p.position = Vec3(0, 0, height);
    p.velocity = v;
    p.angularVelocity = omega;
    m.addBody("wheel", p).addMarker("hub", Vec3::Zero(), frameFromZX(Vec3::UnitY(), Vec3::UnitX()));
    tire = &m.add<Tire>("tire", MarkerRef{"wheel", "hub"}, TireParameters{});
    m.finalize();
  }
  Tire::Contact contact() {
    Workspace ws(m);
    updateKinematics(m, m.initialCoordinates(), m.initialVelocities(), ws);
    return tire->contact(KinematicsView(ws.kin, ws.modes));
  }
  Vec Q() {
    Workspace ws(m);
    updateKinematics(m, m.initialCoordinates(), m.initialVelocities(), ws);
    evaluateForces(m, 0, ws);
    return ws.Q;
  }
};
}  // namespace

TEST(TireElement, AtRestCarriesItsDeflectionAndNothingInPlane) {
  WheelOnRoad w(0.320, Vec3::Zero(), Vec3::Zero());
  const auto c = w.contact();
  ASSERT_TRUE(c.inContact);
  EXPECT_NEAR(c.Fz, 200e3 * (0.3414 - 0.320), 1e-9);
  EXPECT_NEAR(c.kappa, 0.0, 1e-15);
  EXPECT_NEAR(c.alpha, 0.0, 1e-15);
  EXPECT_NEAR(c.Fx, 0.0, 1e-9);  // shifts faded out at standstill
  EXPECT_NEAR(c.Fy, 0.0, 1e-9);
  const Vec Q = w.Q();
  EXPECT_NEAR(Q[2], c.Fz, 1e-9);
  // The load acts at the contact point below the centre: no moment about the centre.
  EXPECT_LT(Q.tail<3>().norm(), 1e-9);
}

TEST(TireElement, LeavesTheRoadAboveItsFreeRadius) {
  WheelOnRoad w(0.35, Vec3(5, 0, 0), Vec3(0, 10, 0));
  EXPECT_FALSE(w.contact().inContact);
  EXPECT_LT(w.Q().norm(), 1e-15);
}

TEST(TireElement, DrivingAndSideSlipGiveTheFormulaForces) {
  // Rolling at 20 m/s, spinning 5 % fast and drifting left at 0.5 m/s.
  const double rho = 0.320, v = 20.0;
  WheelOnRoad w(rho, Vec3(v, 0.5, 0), Vec3(0, 1.05 * v / rho, 0));
  const auto c = w.contact();
  ASSERT_TRUE(c.inContact);
  EXPECT_NEAR(c.kappa, 0.05, 1e-12);
  EXPECT_NEAR(c.alpha, std::atan(0.5 / v), 1e-12);
  const SlipForces f = magicFormula(pacejka2006_205_60R15(0.85), c.Fz, 0.05, std::atan(0.5 / v));
  EXPECT_NEAR(c.Fx, f.Fx, 1e-9);
  EXPECT_NEAR(c.Fy, f.Fy, 1e-9);
  EXPECT_GT(c.Fx, 1000);
  EXPECT_LT(c.Fy, -100);
  const Vec Q = w.Q();
  EXPECT_NEAR(Q[0], c.Fx, 1e-9);
  EXPECT_NEAR(Q[1], c.Fy, 1e-9);
}
