// The 1-norm condition estimator (math/ConditionEstimate.h) against the exact reciprocal
// condition number from the explicit inverse: an estimate of ||A^-1||_1 is a lower bound,
// and Higham's method is rarely more than a factor 3 below it.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "odyn/math/ConditionEstimate.h"

namespace odyn {
namespace {

double exactRcond(const Mat& A) {
  const Mat inv = A.inverse();
  double nA = 0, nI = 0;
  for (Eigen::Index c = 0; c < A.cols(); ++c) {
    nA = std::max(nA, A.col(c).lpNorm<1>());
    nI = std::max(nI, inv.col(c).lpNorm<1>());
  }
  return 1.0 / (nA * nI);
}

void expectClose(const Mat& A, const char* what) {
  ConditionEstimator est;
  const Eigen::PartialPivLU<Mat> lu(A);
  const double r = est.rcond(lu, A), exact = exactRcond(A);
  EXPECT_GE(r, exact * (1 - 1e-10)) << what;  // ||A^-1|| is never overestimated
  EXPECT_LE(r, 3.0 * exact) << what;
}

TEST(ConditionEstimate, MatchesTheExactValueWithinTheMethodsBound) {
  Mat I = Mat::Identity(5, 5);
  ConditionEstimator est;
  EXPECT_NEAR(est.rcond(Eigen::PartialPivLU<Mat>(I), I), 1.0, 1e-14);
  Mat H(6, 6);  // Hilbert: rcond about 1e-8
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) H(i, j) = 1.0 / (i + j + 1);
  expectClose(H, "Hilbert 6");
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n : {2, 3, 10, 40}) {
    for (int trial = 0; trial < 20; ++trial) {
      Mat A(n, n);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) A(i, j) = u(gen);
      A.row(0) *= 1e-3 * (trial + 1);  // badly scaled rows too
      expectClose(A, "random");
    }
  }
}

TEST(ConditionEstimate, ASingularMatrixGivesZeroOrTiny) {
  Mat A = Mat::Ones(3, 3);
  ConditionEstimator est;
  EXPECT_LT(est.rcond(Eigen::PartialPivLU<Mat>(A), A), 1e-15);
}

}  // namespace
}  // namespace odyn
