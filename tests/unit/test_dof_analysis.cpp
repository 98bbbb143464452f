// The sparse rank of the DOF analysis against the dense Gram-Schmidt it replaces on the hot
// path: the same rank, the same degrees of freedom and the same redundant equations on every
// model shipped, on the reference mechanisms and on chains up to 200 bodies, and on a chain
// whose doubled joints make rows redundant.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <filesystem>

#include "odyn/io/ModelFile.h"
#include "odyn/math/Rotation.h"
#include "odyn/models/ReferenceModels.h"
#include "odyn/multibody/constraints/Joints.h"
#include "odyn/system/DofAnalysis.h"
#include "odyn/system/Evaluation.h"

using namespace odyn;

namespace {

void expectSparseMatchesDense(const Model& m, const std::string& what) {
  Workspace wsSparse(m), wsDense(m);
  const State s = m.initialState();
  for (Workspace* ws : {&wsSparse, &wsDense}) {
    updateKinematics(m, s.q, s.v, *ws);
    evaluateConstraints(m, 0.0, *ws);
  }
  const DofReport sparse = analyzeDof(m, wsSparse), dense = analyzeDofDense(m, wsDense);
  EXPECT_EQ(constraintRank(m, wsSparse), dense.rank) << what;
  EXPECT_EQ(sparse.rank, dense.rank) << what;
  EXPECT_EQ(sparse.dof, dense.dof) << what;
  ASSERT_EQ(sparse.redundant.size(), dense.redundant.size()) << what;
  for (std::size_t i = 0; i < dense.redundant.size(); ++i) EXPECT_EQ(sparse.redundant[i].row, dense.redundant[i].row) << what;
  EXPECT_EQ(wsSparse.activeRow, wsDense.activeRow) << what;
}

}  // namespace

TEST(DofAnalysis, SparseRankMatchesDenseOnEveryShippedModel) {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(ODYN_SOURCE_DIR) + "/models")) {
    if (entry.path().extension() != ".yaml") continue;
    const LoadedModel lm = loadModelFile(entry.path().string());
    if (lm.model->numBodies() == 0) continue;
    expectSparseMatchesDense(*lm.model, entry.path().filename().string());
    ++checked;
  }
  EXPECT_GE(checked, 15);
}

TEST(DofAnalysis, SparseRankMatchesDenseOnReferenceMechanismsAndChains) {
  expectSparseMatchesDense(*models::andrewsMechanism(), "andrews");
  expectSparseMatchesDense(*models::haugSliderCrank(), "haug slider-crank");
  expectSparseMatchesDense(*models::parallelFourBar(), "parallel four-bar");
  for (int n : {1, 2, 5, 20}) expectSparseMatchesDense(*models::parallelCrankChain(n), "crank chain " + std::to_string(n));
  for (int n : {1, 10, 200}) expectSparseMatchesDense(*models::sphericalChain(n), "spherical chain " + std::to_string(n));
}

// A 30-body spherical chain whose every third joint is doubled by a second spherical joint
// at the same markers: the sparse rank is that of the chain alone, and the redundant rows
// are exactly the doubles' (the later of each tied pair).
TEST(DofAnalysis, DoubledJointsLowerTheSparseRankByTheirRows) {
  Model m;
  m.ground().addMarker("top", Vec3::Zero());
  const double L = 0.5;
  int doubles = 0;
  for (int k = 0; k < 30; ++k) {
    BodyProperties p;
    p.mass = 1.0;
    p.inertia = Vec3(0.001, 0.021, 0.021).asDiagonal();
    p.position = Vec3((k + 0.5) * L, 0.1 * k, 0);
    Body& b = m.addBody("link" + std::to_string(k), p);
    b.addMarker("a", Vec3(-L / 2, 0, 0));
    b.addMarker("b", Vec3(L / 2, 0, 0));
    const MarkerRef prev = k == 0 ? MarkerRef{"ground", "top"} : MarkerRef{"link" + std::to_string(k - 1), "b"};
    m.add<SphericalJoint>("sph" + std::to_string(k), prev, MarkerRef{b.name(), "a"});
    if (k % 3 == 0) {
      m.add<SphericalJoint>("double" + std::to_string(k), prev, MarkerRef{b.name(), "a"});
      ++doubles;
    }
  }
  m.finalize();
  Workspace ws(m);
  const State s = m.initialState();
  updateKinematics(m, s.q, s.v, ws);
  evaluateConstraints(m, 0.0, ws);
  EXPECT_EQ(constraintRank(m, ws), 90);
  const DofReport r = analyzeDof(m, ws);
  EXPECT_EQ(r.rank, 90);
  EXPECT_EQ(r.dof, 90);
  ASSERT_EQ(r.redundant.size(), static_cast<std::size_t>(3 * doubles));
  for (const auto& e : r.redundant) EXPECT_EQ(e.element.rfind("double", 0), 0u) << e.element;
  expectSparseMatchesDense(m, "doubled chain");
}

// A shaft in two bearings on one axis (a suspension arm's two bushings): 10 equations of rank
// 5, with the axis tilted by eps from a global axis, the shaft turned, the joints in either
// order: rank 5 at every tilt, and the kept rows well conditioned (the projection's solve
// needs that, not just the count). The order dependence of the former model-order analysis,
// which stopped PECE on the settled car, is tested on the car itself
// (vehicle14_speed_follow_pece_vs_ida in tests/CMakeLists.txt).
TEST(DofAnalysis, RankOfTwoBearingsOnOneAxisDoesNotDependOnTheAxisTilt) {
  for (double eps : {0.0, 1e-9, 1e-8, 1e-7, 1e-6, 5e-6, 1e-3, 0.4}) {
    for (bool reversed : {false, true}) {
      Model m;
      const Mat3 frame =
          (Eigen::AngleAxisd(eps, Vec3(0.3, 0.8, 0.5).normalized()) * Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY())).toRotationMatrix();
      const Vec3 axis = frame.col(2), centre(0.31, 0.73, 1.17);
      BodyProperties p;
      p.position = centre;
      p.orientation = quatFromAxisAngle(Vec3(0.2, -0.6, 0.9).normalized(), 0.37);
      Body& shaft = m.addBody("shaft", p);
      for (int k : {0, 1}) {
        const Vec3 at = centre + (k == 0 ? -0.43 : 0.38) * axis;
        const std::string name = "bearing" + std::to_string(k);
        shaft.addMarkerGlobal(name, at, frame);
        m.ground().addMarkerGlobal(name, at, frame);
      }
      for (int k : {0, 1}) {
        const std::string name = "bearing" + std::to_string(reversed ? 1 - k : k);
        m.add<RevoluteJoint>(name, MarkerRef{"shaft", name}, MarkerRef{"ground", name});
      }
      m.finalize();
      Workspace ws(m);
      const State s = m.initialState();
      updateKinematics(m, s.q, s.v, ws);
      evaluateConstraints(m, 0.0, ws);
      const std::string what = "tilt " + std::to_string(eps) + (reversed ? " reversed" : "");
      const DofReport r = analyzeDof(m, ws);
      EXPECT_EQ(r.rank, 5) << what;
      EXPECT_EQ(r.dof, 1) << what;
      EXPECT_EQ(r.redundant.size(), 5u) << what;
      const Mat J = denseConstraintJacobian(m, ws, true);
      ASSERT_EQ(J.rows(), 5) << what;
      const Eigen::JacobiSVD<Mat> svd(J);
      EXPECT_GT(svd.singularValues()(4) / svd.singularValues()(0), 1e-3) << what;
    }
  }
}
