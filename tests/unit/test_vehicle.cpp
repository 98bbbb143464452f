// The Table 1 car on its tires: static equilibrium against vehicle.md section 6.
#include <gtest/gtest.h>

#include <cmath>

#include "odyn/io/ModelFile.h"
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
