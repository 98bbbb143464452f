// SparseLu (math/SparseLu.h) against dense linear algebra on random sparse tall matrices:
// the pivot block's solves and determinant, the prescribed-pivot refactorization, a
// dependent column found; and the sparse coordinate
// partitioning against the dense one on whole runs (issue 12).
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "odyn/integrators/PeceIntegrator.h"
#include "odyn/math/SparseLu.h"
#include "odyn/models/ReferenceModels.h"

namespace odyn {
namespace {

SparseMat randomTall(int m, int k, double density, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1), p(0, 1);
  std::vector<Eigen::Triplet<double, int>> t;
  for (int j = 0; j < k; ++j) {
    t.emplace_back(j, j, 2.0 + u(rng));  // structurally of full rank
    for (int i = 0; i < m; ++i)
      if (p(rng) < density) t.emplace_back(i, j, u(rng));
  }
  SparseMat A(m, k);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

// The k x k block of A's pivot rows, in pivot order.
Mat pivotBlock(const SparseMat& A, const SparseLu& lu) {
  const Mat D(A);
  Mat B(lu.cols(), lu.cols());
  for (int j = 0; j < lu.cols(); ++j) B.row(j) = D.row(lu.pivotRows()[static_cast<std::size_t>(j)]);
  return B;
}

TEST(SparseLu, SolvesAndDeterminantOfThePivotBlock) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const int k = 5 + trial * 3, m = k + 1 + trial % 7;
    const SparseMat A = randomTall(m, k, 0.15, rng);
    SparseLu lu;
    ASSERT_TRUE(lu.factor(A)) << trial;
    const Mat B = pivotBlock(A, lu);
    const Eigen::PartialPivLU<Mat> dense(B);
    EXPECT_NEAR(lu.logAbsDeterminant(), std::log(std::abs(dense.determinant())), 1e-9 * k) << trial;
    const Vec b = Vec::Random(k);
    Vec x = b;
    lu.solve(x);
    EXPECT_LT((B * x - b).norm(), 1e-10 * (1 + x.norm()) * B.norm()) << trial;
    x = b;
    lu.solveTransposed(x);
    EXPECT_LT((B.transpose() * x - b).norm(), 1e-10 * (1 + x.norm()) * B.norm()) << trial;
    // The same pivots prescribed on new values of the pattern: the new block's solves.
    SparseMat A2 = A;
    for (int i = 0; i < A2.nonZeros(); ++i) A2.valuePtr()[i] *= 1.0 + 0.01 * std::sin(i);
    SparseLu again;
    ASSERT_TRUE(again.factor(A2, lu.pivotRows(), lu.columnOrder())) << trial;
    EXPECT_EQ(again.pivotRows(), lu.pivotRows());
    const Mat B2 = pivotBlock(A2, again);
    x = b;
    again.solveTransposed(x);
    EXPECT_LT((B2.transpose() * x - b).norm(), 1e-10 * (1 + x.norm()) * B2.norm()) << trial;
  }
}

TEST(SparseLu, FindsADependentColumn) {
  std::mt19937 rng(3);
  SparseMat A = randomTall(30, 20, 0.2, rng);
  Mat D(A);
  D.col(13) = 0.5 * D.col(2) - 2.0 * D.col(7);  // column 13 depends on 2 and 7
  A = D.sparseView();
  A.makeCompressed();
  SparseLu lu;
  EXPECT_FALSE(lu.factor(A, 1e-10));
}

// The sparse and the dense coordinate partitioning integrate the 3-D revolute chain and
// Andrews' mechanism to the same answer (both at rtol 1e-9, outputs every 0.1 s).
struct Positions final : OutputSink {
  std::vector<Vec> q;
  void output(const State& s, DynamicSystem&) override { q.push_back(s.q); }
};

double runWith(const Model& model, PartitionAlgebra partition, double tEnd, Positions& out, long* repartitions) {
  DynamicSystem sys(model, LinearAlgebra::Sparse);
  State s = model.initialState();
  IntegratorOptions o;
  o.rtol = o.atol = 1e-9;
  o.partition = partition;
  PeceIntegrator pece(o);
  const RunResult r = pece.run(sys, s, tEnd, 0.1, &out, {});
  EXPECT_TRUE(r.completed) << r.message;
  *repartitions = r.stats.repartitions;
  return r.stats.maxPositionViolation;
}

TEST(SparsePartition, AgreesWithTheDenseOne) {
  for (int which = 0; which < 2; ++which) {
    const auto model = which == 0 ? models::revoluteChain(12) : models::andrewsMechanism();
    const double tEnd = which == 0 ? 1.0 : 0.03;
    Positions dense, sparse;
    long rd = 0, rs = 0;
    runWith(*model, PartitionAlgebra::Dense, tEnd, dense, &rd);
    const double violation = runWith(*model, PartitionAlgebra::Sparse, tEnd, sparse, &rs);
    ASSERT_EQ(dense.q.size(), sparse.q.size());
    double worst = 0;
    for (std::size_t k = 0; k < dense.q.size(); ++k) worst = std::max(worst, (dense.q[k] - sparse.q[k]).cwiseAbs().maxCoeff());
    std::printf("%s: largest coordinate difference %.2e, re-partitions dense %ld sparse %ld\n",
                which == 0 ? "revolute chain N = 12" : "Andrews", worst, rd, rs);
    EXPECT_LT(worst, 1e-6);
    EXPECT_LT(violation, 1e-9);
  }
}

}  // namespace
}  // namespace odyn
