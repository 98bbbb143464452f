#pragma once
// Variable-step, variable-order Adams-Bashforth-Moulton PECE for y' = f(t, y), in the manner
// of Shampine & Gordon (1975): an order-k Adams-Bashforth predictor and order-k
// Adams-Moulton corrector on the actual (unequal) past points, written in Newton
// divided-difference form; the difference to the order k+1 corrector is the local error
// estimate; orders 1..12; steps kept constant where possible, doubled or cut otherwise.
#include <functional>
#include <vector>

#include "odyn/core/Types.h"

namespace odyn {

class AdamsStepper {
 public:
  static constexpr int kMaxOrder = 12;
  /// Evaluates f(t, y); returns false when the point cannot be evaluated (the step is then
  /// rejected and retried smaller).
  using Rhs = std::function<bool(double t, const Vec& y, Vec& f)>;

  enum class Status { Ok, StepSizeUnderflow, EvaluationFailed };

  struct Options {
    double rtol = 1e-6, atol = 1e-8;
    double maxStep = INFINITY;
    int maxOrder = kMaxOrder;
  };

  AdamsStepper() = default;
  explicit AdamsStepper(const Options& o) : opt_(o) {}
  void setOptions(const Options& o) { opt_ = o; }
  /// The largest step from now on (an input's feature limits it for a while).
  void setMaxStep(double h) { opt_.maxStep = h; }

  /// Starts (or restarts, after an event or re-partition) at (t0, y0) at order 1. f0 must be
  /// f(t0, y0). h0 = 0 chooses the first step from the tolerances and one trial evaluation
  /// (Hairer, Norsett & Wanner, Solving ODEs I, sec. II.4). Returns false if f failed.
  bool start(double t0, const Vec& y0, const Vec& f0, double h0, const Rhs& f);
  /// Takes one accepted step, not past tStop. f at the new point must be evaluated by the
  /// caller's Rhs as the final "E" of PECE; it is stored.
  Status step(const Rhs& f, double tStop);
  /// y at t within the last step [tPrevious(), t()] from the corrector's polynomial.
  void interpolate(double t, Vec& y) const;
  /// Components that take part in the error test (1) or not (0); empty means all.
  void setErrorMask(std::vector<char> mask) { mask_ = std::move(mask); }
  /// Replaces the current y (after a projection onto constraints; f at it is unchanged).
  void replaceCurrent(const Vec& y) { y_ = y; }
  /// An extra acceptance test after the final evaluation of a step: the measure it returns
  /// (in units of the error tolerance, like the local error estimate) must be <= 1 for the
  /// step to be accepted, else the step is retried smaller. PECE measures there how far the
  /// projection moved the dependent coordinates, which its error estimate cannot see.
  using AcceptanceCheck = std::function<double(const Vec& yCorrected)>;
  void setAcceptanceCheck(AcceptanceCheck check) { accept_ = std::move(check); }
  static constexpr int kMaxCheckRejections = 12;
  /// Steps accepted although the acceptance check still failed after kMaxCheckRejections.
  long checkOverrides() const { return checkOverrides_; }
  /// The error-weighted max norm of e at the points y0 and y1 over the error mask (or over
  /// every component where `all`); NaN counts as infinite.
  double weightedNorm(const Vec& e, const Vec& y0, const Vec& y1, bool all) const;

  double t() const { return t_; }
  double tPrevious() const { return tPrev_; }
  const Vec& y() const { return y_; }
  int order() const { return k_; }
  double lastStep() const { return t_ - tPrev_; }
  long evaluations() const { return evals_; }
  long rejections() const { return rejected_; }

 private:
  // Weights W_i = int_a^b prod_{j<i} (s - s_j) ds for nodes s_1..s_m (in units of h).
  static void newtonWeights(const double* s, int m, double a, double b, double* W);
  // Divided differences of columns F(:, 0..m-1) on nodes s, into D (same shape).
  static void dividedDifferences(const double* s, int m, const Mat& F, Mat& D);
  double errorNorm(const Vec& e, const Vec& y0, const Vec& y1) const;
  // The error estimates of a corrected step at orders kk, kk-1, kk-2 and kk+1.
  struct Estimates {
    double err = INFINITY, km1 = INFINITY, km2 = INFINITY, kp1 = INFINITY;
  };
  // P: Adams-Bashforth of order kk over step h into yp_.
  void predict(int kk, double h, double* s, double* W);
  // C: Adams-Moulton on fp_ (at t + h) and the kk-1 most recent points into yc_.
  Estimates correct(int kk, double h, double* s, double* W);
  // Accepts the corrected point at tn1 with rate fc: the history shifts.
  void acceptPoint(double tn1, const Vec& fc, int kk);
  // Order and step for the next step after an accepted one (the start phase doubles both).
  void chooseNext(int kk, double h, bool clipped, const Estimates& est);
  // After a rejected step (ok = the evaluations worked): a smaller step and order.
  void reject(bool ok, int kk, double h, int failures, const Estimates& est);

  Options opt_;
  std::vector<char> mask_;
  AcceptanceCheck accept_;
  double t_ = 0, tPrev_ = 0, h_ = 0;
  int k_ = 1;
  int nHist_ = 0;        // accepted points held (f values), most recent first
  Vec tHist_;            // times of held points
  Mat fHist_;            // columns: f at held points
  Vec y_, yPrev_;
  int equalSteps_ = 0;   // consecutive steps taken with the same h
  bool startPhase_ = true;
  long evals_ = 0, rejected_ = 0, checkOverrides_ = 0;
  // Work arrays.
  int kLast_ = 1;         // order of the last accepted step (for interpolation)
  mutable Mat F_, D_;
  Vec yp_, fp_, yc_, e_, ek_, fc_;
};

}  // namespace odyn
