// Model files: composition (prefix, mirroring, placement), overrides, and a file that must
// build exactly the model the code builds.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "odyn/core/Error.h"
#include "odyn/integrators/PeceIntegrator.h"
#include "odyn/io/ModelFile.h"
#include "odyn/math/Rotation.h"
#include "odyn/system/Evaluation.h"
#include "odyn/system/KinematicAnalysis.h"
#include "odyn/models/CvtPowertrain.h"

using namespace odyn;

#ifndef ODYN_SOURCE_DIR
#error "ODYN_SOURCE_DIR must be defined"
#endif

namespace {
const std::string kData = std::string(ODYN_SOURCE_DIR) + "/tests/data/";
const std::string kModels = std::string(ODYN_SOURCE_DIR) + "/models/";

State runToEnd(const Model& m, double tEnd) {
  DynamicSystem sys(m, LinearAlgebra::Sparse);
  State s = m.initialState();
  IntegratorOptions o;
  o.rtol = o.atol = 1e-11;
  const RunResult r = PeceIntegrator(o).run(sys, s, tEnd, tEnd, nullptr, {});
  EXPECT_TRUE(r.completed) << r.message;
  return s;
}
}  // namespace

TEST(ModelFiles, MirroredAndPlacedPartsMoveAsTheirImages) {
  LoadedModel lm = loadModelFile(kData + "parts/two_arms.yaml");
  const Model& m = *lm.model;
  const State s = runToEnd(m, 2.0);
  const int L = m.findBody("left_arm")->coordinateOffset(), R = m.findBody("right_arm")->coordinateOffset(),
            P = m.findBody("moved_arm")->coordinateOffset();
  // Mirror y -> -y: positions (x, -y, z), Euler parameters (e0, -e1, e2, -e3).
  const double sign[7] = {1, -1, 1, 1, -1, 1, -1};
  for (int k = 0; k < 7; ++k) EXPECT_NEAR(s.q[R + k], sign[k] * s.q[L + k], 1e-10) << k;
  // Placement: the same motion 2 m along x.
  EXPECT_NEAR(s.q[P], s.q[L] + 2.0, 1e-10);
  for (int k = 1; k < 7; ++k) EXPECT_NEAR(s.q[P + k], s.q[L + k], 1e-10) << k;
  // The arm did swing (a non-trivial check).
  EXPECT_GT(std::abs(s.q[L + 1] - 0.8), 0.1);
  // Names carry the prefixes.
  EXPECT_NE(m.findBody("right_arm"), nullptr);
  EXPECT_EQ(m.findBody("arm"), nullptr);
}

// Issue 10: a part placed with a rotation was silently re-oriented by the assembly, because
// marker axes given with point_global were read in the body frame (the composer, rightly,
// had turned them as global). Now the placed part is consistent as written: the assembly
// moves nothing, and the turned arm swings as the turned image of the original.
TEST(ModelFiles, RotatedPartIsConsistentAsPlacedAndMovesAsItsImage) {
  LoadedModel lm = loadModelFile(kData + "parts/turned_arms.yaml");
  const Model& m = *lm.model;
  State s0 = m.initialState();
  const Vec q0 = s0.q;
  Workspace ws(m);
  assemblePositions(m, s0, ws);
  EXPECT_LT((s0.q - q0).cwiseAbs().maxCoeff(), 1e-12) << "the assembly had to move the bodies";
  const State s = runToEnd(m, 2.0);
  const int L = m.findBody("left_arm")->coordinateOffset(), T = m.findBody("turned_arm")->coordinateOffset();
  const Mat3 Rz = rotationMatrix(quatFromAxisAngle(Vec3::UnitZ(), std::numbers::pi / 2));
  const Vec3 rl = s.q.segment<3>(L), rt = s.q.segment<3>(T);
  EXPECT_LT((rt - (Rz * rl + Vec3(1, 2, 0))).norm(), 1e-9);
  const Mat3 Al = rotationMatrix(s.q.segment<4>(L + 3).normalized()), At = rotationMatrix(s.q.segment<4>(T + 3).normalized());
  EXPECT_LT((At - Rz * Al).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_GT((s.q.segment<3>(L) - q0.segment<3>(L)).norm(), 0.05);  // it did swing
}

TEST(ModelFiles, OverridesChangeNamedParameters) {
  LoadedModel a = loadModelFile(kModels + "cvt_powertrain.yaml");
  LoadedModel b = loadModelFile(kModels + "cvt_powertrain.yaml",
                                {ParameterOverride::parse("clutch.mu=0.05"), ParameterOverride::parse("simulation.t_end=3")});
  EXPECT_DOUBLE_EQ(b.simulation.tEnd, 3.0);
  const State sa = runToEnd(*a.model, 3.0), sb = runToEnd(*b.model, 3.0);
  // Less friction: the clutch has not locked yet at 3 s and the car is slower.
  EXPECT_EQ(sa.modes[1], 1);  // clutch mode slot (after the actuator's latch)
  EXPECT_NE(sb.modes[1], 1);
  // Overrides that do not fit are blamed on the override (issue 17), not on a line of the file.
  EXPECT_THROW(loadModelFile(kModels + "cvt_powertrain.yaml", {ParameterOverride::parse("clutch.colour=red")}), OverrideError);
  EXPECT_THROW(loadModelFile(kModels + "cvt_powertrain.yaml", {ParameterOverride::parse("nobody.mu=1")}), OverrideError);
  EXPECT_THROW(loadModelFile(kModels + "cvt_powertrain.yaml", {ParameterOverride::parse("clutch.mu=abc")}), OverrideError);
  // A map may stand for a number: an input (or a time function).
  EXPECT_NO_THROW(loadModelFile(kModels + "cvt_powertrain.yaml", {ParameterOverride::parse("driver.pedal={input: pedal}")}));
}

TEST(ModelFiles, CvtPowertrainFileBuildsTheTable2Model) {
  // The file and the code-built model must give the same launch, state by state.
  LoadedModel f = loadModelFile(kModels + "cvt_powertrain.yaml");
  auto c = models::cvtPowertrain();
  ASSERT_EQ(f.model->numPowertrainStates(), c->numPowertrainStates());
  const State sf = runToEnd(*f.model, 5.0), sc = runToEnd(*c, 5.0);
  EXPECT_LT((sf.z - sc.z).cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, sc.z.cwiseAbs().maxCoeff()));
}

// Tires in a mirrored part: the mirrored wheel's hub axis points right, and the tire becomes
// the right-side tire. Rolling forward at 20 m/s and sliding outwards at 0.5 m/s as mirror
// images, the two wheels get mirror-image loads: Fx, Fz equal, Fy opposite, and the torques
// (a pseudovector, body axes) mirrored, M w' = (-wx, wy, -wz) for M = diag(1, -1, 1).
TEST(ModelFiles, TiresInAMirroredPartAreTheOtherSidesTires) {
  LoadedModel lm = loadModelFile(kData + "parts/two_wheels.yaml");
  const Model& m = *lm.model;
  State s = m.initialState();
  const Body& L = *m.findBody("left_wheel");
  const Body& R = *m.findBody("right_wheel");
  const double v = 20.0, rho = 0.320;
  s.v.segment<3>(L.velocityOffset()) = Vec3(v, 0.5, 0);
  s.v.segment<3>(R.velocityOffset()) = Vec3(v, -0.5, 0);
  // Rolling forward: +y spin for both bodies (an angular velocity is a pseudovector: its y
  // component is unchanged by the mirror). The right body's frame is the left's mirror image.
  s.v.segment<3>(L.velocityOffset() + 3) = Vec3(0, v / rho, 0);
  const Mat3 Ar = rotationMatrix(s.q.segment<4>(R.coordinateOffset() + 3));
  s.v.segment<3>(R.velocityOffset() + 3) = Ar.transpose() * Vec3(0, v / rho, 0);
  Workspace ws(m);
  updateKinematics(m, s.q, s.v, ws);
  evaluateForces(m, 0.0, ws);
  const Vec3 FL = ws.Q.segment<3>(L.velocityOffset()), FR = ws.Q.segment<3>(R.velocityOffset());
  const Mat3 Al = rotationMatrix(s.q.segment<4>(L.coordinateOffset() + 3));
  const Vec3 TL = Al * ws.Q.segment<3>(L.velocityOffset() + 3), TR = Ar * ws.Q.segment<3>(R.velocityOffset() + 3);
  EXPECT_GT(std::abs(FL.y()), 100.0);
  EXPECT_NEAR(FR.x(), FL.x(), 1e-9 * FL.norm());
  EXPECT_NEAR(FR.y(), -FL.y(), 1e-9 * FL.norm());
  EXPECT_NEAR(FR.z(), FL.z(), 1e-9 * FL.norm());
  EXPECT_NEAR(TR.x(), -TL.x(), 1e-9 * TL.norm());
  EXPECT_NEAR(TR.y(), TL.y(), 1e-9 * TL.norm());
  EXPECT_NEAR(TR.z(), -TL.z(), 1e-9 * TL.norm());
  EXPECT_GT(std::abs(TL.z()), 10.0);  // the aligning moment is part of the check
}
