#pragma once
// ConditionEstimator: the reciprocal condition number of a square matrix in the 1-norm,
// from its LU factors, by Hager's method as refined by Higham (N. J. Higham, "FORTRAN codes
// for estimating the one-norm of a real or complex matrix", ACM TOMS 14 (1988) 381-396,
// Algorithm 4.1, the method of LAPACK's xLACON): a few solves with A and A^T, no inverse
// formed. It keeps its scratch, so repeated estimates on a hot path do not allocate.
#include <Eigen/LU>

#include "odyn/core/Types.h"

namespace odyn {

class ConditionEstimator {
 public:
  /// 1 / (||A||_1 ||A^-1||_1, estimated) for the matrix A that `lu` factored; 0 when A is
  /// exactly singular or empty.
  double rcond(const Eigen::PartialPivLU<Mat>& lu, const Mat& A);

 private:
  double inverseNormEstimate(const Eigen::PartialPivLU<Mat>& lu);
  void solve(const Eigen::PartialPivLU<Mat>& lu, const Vec& b, Vec& x);
  void solveTransposed(const Eigen::PartialPivLU<Mat>& lu, const Vec& b, Vec& x);
  Vec x_, y_, xi_, z_, t_;
};

}  // namespace odyn
