#pragma once
// ConditionEstimator: the reciprocal condition number of a square matrix in the 1-norm,
// from its LU factors, by Hager's method as refined by Higham (N. J. Higham, "FORTRAN codes
// for estimating the one-norm of a real or complex matrix", ACM TOMS 14 (1988) 381-396,
// Algorithm 4.1, the method of LAPACK's xLACON): a few solves with A and A^T, no inverse
// formed. It keeps its scratch, so repeated estimates on a hot path do not allocate.
#include <Eigen/LU>

#include "odyn/core/Types.h"

namespace odyn {

/// What the estimator needs of a factored square matrix A: solves with A and A^T, in place.
class FactoredMatrix {
 public:
  virtual ~FactoredMatrix() = default;
  virtual Eigen::Index size() const = 0;
  /// b <- A^-1 b.
  virtual void solveInPlace(Vec& b) const = 0;
  /// b <- A^-T b.
  virtual void solveTransposedInPlace(Vec& b) const = 0;
};

class ConditionEstimator {
 public:
  /// 1 / (||A||_1 ||A^-1||_1, estimated) for the matrix A that `lu` factored; 0 when A is
  /// exactly singular or empty.
  double rcond(const Eigen::PartialPivLU<Mat>& lu, const Mat& A);
  /// The same for any factored matrix, given ||A||_1.
  double rcond(const FactoredMatrix& A, double normA);

 private:
  double inverseNormEstimate(const FactoredMatrix& A);
  void solve(const FactoredMatrix& A, const Vec& b, Vec& x);
  void solveTransposed(const FactoredMatrix& A, const Vec& b, Vec& x);
  Vec x_, y_, xi_, z_, denseScratch_;
};

}  // namespace odyn
