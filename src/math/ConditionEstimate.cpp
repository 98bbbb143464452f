#include "odyn/math/ConditionEstimate.h"

#include <cmath>

namespace odyn {

namespace {
double signOf(double v) { return v >= 0 ? 1.0 : -1.0; }
}  // namespace

// x = A^-1 b with PA = LU, in place on preallocated vectors (Eigen's solve() allocates).
void ConditionEstimator::solve(const Eigen::PartialPivLU<Mat>& lu, const Vec& b, Vec& x) {
  x.noalias() = lu.permutationP() * b;
  lu.matrixLU().triangularView<Eigen::UnitLower>().solveInPlace(x);
  lu.matrixLU().triangularView<Eigen::Upper>().solveInPlace(x);
}

// x = A^-T b: A^T = U^T L^T P, so x = P^T L^-T U^-T b.
void ConditionEstimator::solveTransposed(const Eigen::PartialPivLU<Mat>& lu, const Vec& b, Vec& x) {
  t_ = b;
  lu.matrixLU().triangularView<Eigen::Upper>().transpose().solveInPlace(t_);
  lu.matrixLU().triangularView<Eigen::UnitLower>().transpose().solveInPlace(t_);
  x.noalias() = lu.permutationP().transpose() * t_;
}

double ConditionEstimator::inverseNormEstimate(const Eigen::PartialPivLU<Mat>& lu) {
  const Eigen::Index n = lu.rows();
  x_.setConstant(n, 1.0 / static_cast<double>(n));
  y_.resize(n);
  xi_.resize(n);
  z_.resize(n);
  t_.resize(n);
  solve(lu, x_, y_);
  double est = y_.lpNorm<1>();
  if (n == 1) return est;
  for (Eigen::Index i = 0; i < n; ++i) xi_[i] = signOf(y_[i]);
  solveTransposed(lu, xi_, z_);
  for (int k = 2; k <= 5; ++k) {
    Eigen::Index j = 0;
    z_.cwiseAbs().maxCoeff(&j);
    if (k > 2 && std::abs(z_[j]) <= z_.dot(x_)) break;  // no better unit vector
    x_.setZero();
    x_[j] = 1.0;
    solve(lu, x_, y_);
    const double previous = est;
    est = y_.lpNorm<1>();
    bool sameSigns = true;
    for (Eigen::Index i = 0; i < n && sameSigns; ++i) sameSigns = signOf(y_[i]) == xi_[i];
    if (sameSigns || est <= previous) {
      est = std::max(est, previous);
      break;
    }
    for (Eigen::Index i = 0; i < n; ++i) xi_[i] = signOf(y_[i]);
    solveTransposed(lu, xi_, z_);
  }
  // Higham's extra estimate from a vector of alternating signs and growing size, which
  // catches the matrices the iteration underestimates.
  for (Eigen::Index i = 0; i < n; ++i)
    x_[i] = (i % 2 == 0 ? 1.0 : -1.0) * (1.0 + static_cast<double>(i) / static_cast<double>(n - 1));
  solve(lu, x_, y_);
  const double alternative = 2.0 * y_.lpNorm<1>() / (3.0 * static_cast<double>(n));
  return std::max(est, alternative);
}

double ConditionEstimator::rcond(const Eigen::PartialPivLU<Mat>& lu, const Mat& A) {
  if (A.rows() == 0) return 0.0;
  double normA = 0;
  for (Eigen::Index c = 0; c < A.cols(); ++c) normA = std::max(normA, A.col(c).lpNorm<1>());
  const double inverseNorm = inverseNormEstimate(lu);
  if (!(normA > 0) || !(inverseNorm > 0) || !std::isfinite(inverseNorm)) return 0.0;
  return 1.0 / (normA * inverseNorm);
}

}  // namespace odyn
