#include "odyn/integrators/AdamsStepper.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace odyn {

namespace {
constexpr int kHist = AdamsStepper::kMaxOrder + 2;
}

void AdamsStepper::newtonWeights(const double* s, int m, double a, double b, double* W) {
  // c holds the coefficients of prod_{j<i} (x - s_j), lowest degree first.
  double c[kHist + 2] = {1.0};
  int deg = 0;
  for (int i = 0; i < m; ++i) {
    double integral = 0, ap = a, bp = b;
    for (int d = 0; d <= deg; ++d) {
      integral += c[d] * (bp - ap) / (d + 1);
      ap *= a;
      bp *= b;
    }
    W[i] = integral;
    // Multiply by (x - s_i).
    c[deg + 1] = 0;
    for (int d = deg + 1; d >= 1; --d) c[d] = c[d - 1] - s[i] * c[d];
    c[0] = -s[i] * c[0];
    ++deg;
  }
}

void AdamsStepper::dividedDifferences(const double* s, int m, const Mat& F, Mat& D) {
  D.leftCols(m) = F.leftCols(m);
  for (int j = 1; j < m; ++j)
    for (int i = m - 1; i >= j; --i) D.col(i) = (D.col(i) - D.col(i - 1)) / (s[i] - s[i - j]);
}

double AdamsStepper::errorNorm(const Vec& e, const Vec& y0, const Vec& y1) const {
  return weightedNorm(e, y0, y1, false);
}

double AdamsStepper::weightedNorm(const Vec& e, const Vec& y0, const Vec& y1, bool all) const {
  double n = 0;
  for (int i = 0; i < e.size(); ++i) {
    if (!all && !mask_.empty() && !mask_[static_cast<std::size_t>(i)]) continue;
    const double w = opt_.rtol * std::max(std::abs(y0[i]), std::abs(y1[i])) + opt_.atol;
    const double r = std::abs(e[i]) / w;
    if (!(r <= n)) n = r;  // NaN propagates: max() would drop it and accept the step
  }
  return std::isnan(n) ? INFINITY : n;
}

bool AdamsStepper::start(double t0, const Vec& y0, const Vec& f0, double h0, const Rhs& f) {
  const int n = static_cast<int>(y0.size());
  tHist_.resize(kHist);
  fHist_.resize(n, kHist);
  F_.resize(n, kHist);
  D_.resize(n, kHist);
  nHist_ = 1;
  tHist_[0] = t0;
  fHist_.col(0) = f0;
  y_ = y0;
  yPrev_ = y0;
  t_ = tPrev_ = t0;
  k_ = kLast_ = 1;
  startPhase_ = true;
  equalSteps_ = 0;
  if (h0 > 0) {
    h_ = std::min(h0, opt_.maxStep);
    return true;
  }
  // Starting step: a trial explicit Euler step estimates the second derivative.
  const double d0 = errorNorm(y0, y0, y0), d1 = errorNorm(f0, y0, y0);
  double ht = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
  ht = std::min(ht, opt_.maxStep);
  const Vec y1 = y0 + ht * f0;
  Vec f1(n);
  ++evals_;
  if (!f(t0 + ht, y1, f1)) {
    h_ = 0.01 * ht;
    return false;
  }
  const double d2 = errorNorm(f1 - f0, y0, y0) / ht;
  const double m = std::max(d1, d2);
  const double h1 = m <= 1e-15 ? std::max(1e-6, ht * 1e-3) : std::sqrt(0.01 / m);
  h_ = std::min({100 * ht, h1, opt_.maxStep});
  return true;
}

void AdamsStepper::predict(int kk, double h, double* s, double* W) {
  for (int j = 0; j < kk; ++j) s[j] = (tHist_[j] - t_) / h;
  F_.leftCols(kk) = fHist_.leftCols(kk);
  dividedDifferences(s, kk, F_, D_);
  newtonWeights(s, kk, 0.0, 1.0, W);
  yp_ = y_;
  for (int i = 0; i < kk; ++i) yp_ += h * W[i] * D_.col(i);
}

AdamsStepper::Estimates AdamsStepper::correct(int kk, double h, double* s, double* W) {
  // The next terms of the Newton form give the error estimates at the other orders.
  const int m = std::min(kk + 2, nHist_ + 1);
  Estimates est;
  s[0] = 1.0;
  F_.col(0) = fp_;
  for (int j = 1; j < m; ++j) {
    s[j] = (tHist_[j - 1] - t_) / h;
    F_.col(j) = fHist_.col(j - 1);
  }
  dividedDifferences(s, m, F_, D_);
  newtonWeights(s, m, 0.0, 1.0, W);
  yc_ = y_;
  for (int i = 0; i < kk; ++i) yc_ += h * W[i] * D_.col(i);
  e_ = h * W[kk] * D_.col(kk);
  est.err = errorNorm(e_, y_, yc_);
  auto other = [&](int order) {
    ek_ = h * W[order] * D_.col(order);
    return errorNorm(ek_, y_, yc_);
  };
  if (kk >= 2) est.km1 = other(kk - 1);
  if (kk >= 3) est.km2 = other(kk - 2);
  if (m >= kk + 2) est.kp1 = other(kk + 1);
  return est;
}

void AdamsStepper::reject(bool ok, int kk, double h, int failures, const Estimates& est) {
  ++rejected_;
  startPhase_ = false;
  equalSteps_ = 0;
  if (!ok) {
    h_ = 0.25 * h;
    k_ = 1;
    return;
  }
  if (kk >= 2 && est.km1 < est.err) k_ = kk - 1;
  if (failures >= 3) k_ = 1;
  const double r = 0.9 * std::pow(est.err, -1.0 / (kk + 1));
  h_ = h * std::clamp(r, 0.1, 0.5);
}

void AdamsStepper::acceptPoint(double tn1, const Vec& fc, int kk) {
  const int keep = std::min(nHist_ + 1, kHist);
  for (int j = keep - 1; j >= 1; --j) {
    tHist_[j] = tHist_[j - 1];
    fHist_.col(j) = fHist_.col(j - 1);
  }
  tHist_[0] = tn1;
  fHist_.col(0) = fc;
  nHist_ = keep;
  tPrev_ = t_;
  t_ = tn1;
  yPrev_ = y_;
  y_ = yc_;
  kLast_ = kk;
}

void AdamsStepper::chooseNext(int kk, double h, bool clipped, const Estimates& est) {
  if (startPhase_) {
    // Raise the order and double the step while the errors keep falling.
    if ((kk >= 2 && est.km1 <= est.err) || est.err * std::pow(2.0, kk + 1) > 0.5 || kk >= opt_.maxOrder) {
      startPhase_ = false;
    } else {
      k_ = kk + 1;
      h_ = 2 * h;
      equalSteps_ = 0;
      return;
    }
  }
  int knew = kk;
  double enew = est.err;
  if (kk >= 2 && std::max(est.km1, kk >= 3 ? est.km2 : 0.0) <= est.err) {
    knew = kk - 1;
    enew = est.km1;
  } else if (kk < opt_.maxOrder && equalSteps_ >= kk + 1 && est.kp1 < est.err) {
    knew = kk + 1;
    enew = est.kp1;
  }
  const double r = std::pow(0.5 / std::max(enew, 1e-300), 1.0 / (knew + 1));
  double hnew = h;
  if (clipped) hnew = std::max(h, h_);  // a step shortened to hit tStop says nothing new
  else if (r >= 2.0) hnew = 2 * h;
  else if (r < 1.0) hnew = h * std::clamp(r, 0.5, 0.9);
  equalSteps_ = (hnew == h && !clipped) ? equalSteps_ + 1 : 0;
  h_ = hnew;
  k_ = knew;
}

AdamsStepper::Status AdamsStepper::step(const Rhs& f, double tStop) {
  const int n = static_cast<int>(y_.size());
  double s[kHist + 1], W[kHist + 1];
  int failures = 0, checkRejections = 0;
  for (;;) {
    double h = std::min(h_, opt_.maxStep);
    bool clipped = false;
    // Land exactly on tStop; stretch a step that would leave a sliver before it.
    if (t_ + h >= tStop - 1e-3 * h) {
      h = tStop - t_;
      clipped = true;
    }
    if (!(h > 8 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(t_))))
      return Status::StepSizeUnderflow;
    const double tn1 = clipped ? tStop : t_ + h;
    const int kk = std::min({k_, nHist_, std::min(opt_.maxOrder, kMaxOrder)});
    predict(kk, h, s, W);
    fp_.resize(n);
    ++evals_;
    bool ok = f(tn1, yp_, fp_);  // E
    Estimates est;
    if (ok) est = correct(kk, h, s, W);
    Vec& fc = fc_;
    fc.resize(n);
    if (ok && est.err <= 1.0) {
      ++evals_;
      ok = f(tn1, yc_, fc);  // the final E of PECE
      if (ok && accept_) {
        const double pe = accept_(yc_);
        // Rejected below like a local error; after kMaxCheckRejections in one step the
        // step is taken and counted, so the caller can warn (a floor the check cannot
        // resolve must not end the run by step-size underflow).
        if (!(pe <= 1.0)) {
          if (++checkRejections < kMaxCheckRejections) est.err = std::isfinite(pe) ? pe : 1e10;
          else ++checkOverrides_;
        }
      }
    }
    if (!ok || !(est.err <= 1.0)) {
      ++failures;
      reject(ok, kk, h, failures, est);
      if (!ok && failures > 30) return Status::EvaluationFailed;
      continue;
    }
    acceptPoint(tn1, fc, kk);
    chooseNext(kk, h, clipped, est);
    return Status::Ok;
  }
}

void AdamsStepper::interpolate(double t, Vec& y) const {
  const double h = t_ - tPrev_;
  if (h == 0) {
    y = y_;
    return;
  }
  double s[kHist + 1], W[kHist + 1];
  const int kk = std::min(kLast_, nHist_);
  for (int j = 0; j < kk; ++j) s[j] = (tHist_[j] - t_) / h;
  F_.leftCols(kk) = fHist_.leftCols(kk);
  dividedDifferences(s, kk, F_, D_);
  newtonWeights(s, kk, 0.0, (t - t_) / h, W);
  y = y_;
  for (int i = 0; i < kk; ++i) y += h * W[i] * D_.col(i);
}

}  // namespace odyn
