// The Table 1 car on its tires: static equilibrium against vehicle.md section 6.
#include <gtest/gtest.h>

#include <cmath>

#include "odyn/io/ModelFile.h"
#include "odyn/math/Rotation.h"
#include "odyn/system/DofAnalysis.h"
#include "odyn/system/Evaluation.h"
#include "odyn/system/StaticEquilibrium.h"
#include "odyn/vehicle/Tire.h"

using namespace odyn;

TEST(Vehicle14, StaticEquilibriumOnTheTiresMatchesVehicleMd) {
  LoadedModel lm = loadModelFile(std::string(ODYN_SOURCE_DIR) + "/tests/data/vehicle14_static.yaml");
  const Model& m = *lm.model;
  Workspace ws(m);
  State s = m.initialState();
  const StaticResult r = solveStaticEquilibrium(m, s, ws);
  EXPECT_LT(r.residual, 1e-9);
  updateKinematics(m, s.q, s.v, ws);
  const KinematicsView kin(ws.kin, ws.modes);
  double load[4], total = 0;
  const char* names[4] = {"tire_fl", "tire_fr", "tire_rl", "tire_rr"};
  for (int k = 0; k < 4; ++k) {
    for (const auto& f : m.forces())
      if (f->name() == names[k]) load[k] = dynamic_cast<const Tire&>(*f).contact(kin).Fz;
    total += load[k];
  }
  double mass = 0;
  for (const auto& b : m.bodies()) mass += b->mass();
  const double weight = mass * 9.80665;
  EXPECT_NEAR(total / weight, 1.0, 1e-9);
  EXPECT_NEAR(load[0] / 4280.5, 1.0, 5e-3);
  EXPECT_NEAR(load[1] / 4280.5, 1.0, 5e-3);
  EXPECT_NEAR(load[2] / 2736.7, 1.0, 5e-3);
  EXPECT_NEAR(load[3] / 2736.7, 1.0, 5e-3);
  EXPECT_NEAR(load[0], load[1], 1e-6 * load[0]);  // symmetric
  // Body level: the chassis stays within 0.2 deg of its design attitude, at design height.
  const int oc = m.findBody("chassis")->coordinateOffset();
  const Vec3 e = s.q.segment<3>(oc + 4);
  EXPECT_LT(2 * std::asin(std::min(1.0, e.norm())) * 180 / M_PI, 0.2);
  EXPECT_NEAR(s.q[oc + 2], 0.550, 2e-3);
  RecordProperty("loads", std::to_string(load[0]) + " " + std::to_string(load[2]));
}

// The redundant axial row of each front corner must be chosen so that the kept rows stay well
// conditioned when the whole car is turned (pitch, roll, yaw). Dropping the last row of each
// dependent group in model order (the spherical z once the pivot axes are no longer global x)
// kept rows whose independence fell with the angle, and the coupled launch stopped as singular.
TEST(Vehicle14, RedundantRowsStayWellConditionedWhenTheCarIsTurned) {
  LoadedModel lm = loadModelFile(std::string(ODYN_SOURCE_DIR) + "/models/vehicle14_multibody.yaml");
  const Model& m = *lm.model;
  for (const Vec3& axisAngle : {Vec3(0, 0, 0), Vec3(0, 1e-3, 0), Vec3(2e-4, 0, 0), Vec3(1e-6, -3e-5, 0.4)}) {
    Workspace ws(m);
    State s = m.initialState();
    // A rigid rotation of the whole assembly about the origin keeps every constraint satisfied.
    const Quat dp = axisAngle.norm() > 0 ? quatFromAxisAngle(axisAngle.normalized(), axisAngle.norm()) : Quat(1, 0, 0, 0);
    const Mat3 A = rotationMatrix(dp);
    for (const auto& b : m.bodies()) {
      if (b->isGround()) continue;
      const int o = b->coordinateOffset();
      s.q.segment<3>(o) = A * Vec3(s.q.segment<3>(o));
      s.q.segment<4>(o + 3) = quatMultiply(dp, Quat(s.q.segment<4>(o + 3)));
    }
    updateKinematics(m, s.q, s.v, ws);
    evaluateConstraints(m, 0.0, ws);
    EXPECT_LT(ws.phi.cwiseAbs().maxCoeff(), 1e-12);
    const DofReport r = analyzeDof(m, ws);
    EXPECT_EQ(r.rank, 52);
    EXPECT_EQ(r.dof, 14);
    ASSERT_EQ(r.redundant.size(), 2u);
    // One axial row per side (x at design, the chassis x direction when turned).
    EXPECT_NE(r.redundant[0].element.find("_l_"), std::string::npos) << r.redundant[0].element;
    EXPECT_NE(r.redundant[1].element.find("_r_"), std::string::npos) << r.redundant[1].element;
    const WeakestEquation w = weakestActiveEquation(m, ws);
    EXPECT_GT(w.independence, 1e-2) << "angle " << axisAngle.transpose() << ": " << w.equation.element << " "
                                    << w.equation.equation;
  }
}
