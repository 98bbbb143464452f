#include "odyn/math/ConditionEstimate.h"

#include <cmath>

namespace odyn {

namespace {
double signOf(double v) { return v >= 0 ? 1.0 : -1.0; }

// A dense PA = LU, solved in place on preallocated vectors (Eigen's solve() allocates).
class DenseLuSolves final : public FactoredMatrix {
 public:
  DenseLuSolves(const Eigen::PartialPivLU<Mat>& lu, Vec& scratch) : lu_(lu), t_(scratch) {}
  Eigen::Index size() const override { return lu_.rows(); }
  void solveInPlace(Vec& b) const override {
    t_.noalias() = lu_.permutationP() * b;
    lu_.matrixLU().triangularView<Eigen::UnitLower>().solveInPlace(t_);
    lu_.matrixLU().triangularView<Eigen::Upper>().solveInPlace(t_);
    b = t_;
  }
  // A^T = U^T L^T P, so A^-T b = P^T L^-T U^-T b.
  void solveTransposedInPlace(Vec& b) const override {
    lu_.matrixLU().triangularView<Eigen::Upper>().transpose().solveInPlace(b);
    lu_.matrixLU().triangularView<Eigen::UnitLower>().transpose().solveInPlace(b);
    t_.noalias() = lu_.permutationP().transpose() * b;
    b = t_;
  }

 private:
  const Eigen::PartialPivLU<Mat>& lu_;
  Vec& t_;
};
}  // namespace

void ConditionEstimator::solve(const FactoredMatrix& A, const Vec& b, Vec& x) {
  x = b;
  A.solveInPlace(x);
}

void ConditionEstimator::solveTransposed(const FactoredMatrix& A, const Vec& b, Vec& x) {
  x = b;
  A.solveTransposedInPlace(x);
}

double ConditionEstimator::inverseNormEstimate(const FactoredMatrix& lu) {
  const Eigen::Index n = lu.size();
  x_.setConstant(n, 1.0 / static_cast<double>(n));
  y_.resize(n);
  xi_.resize(n);
  z_.resize(n);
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
  denseScratch_.resize(A.rows());
  return rcond(DenseLuSolves(lu, denseScratch_), normA);
}

double ConditionEstimator::rcond(const FactoredMatrix& lu, double normA) {
  if (lu.size() == 0) return 0.0;
  const double inverseNorm = inverseNormEstimate(lu);
  if (!(normA > 0) || !(inverseNorm > 0) || !std::isfinite(inverseNorm)) return 0.0;
  return 1.0 / (normA * inverseNorm);
}

}  // namespace odyn
