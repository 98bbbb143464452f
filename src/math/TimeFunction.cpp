#include "odyn/math/TimeFunction.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace odyn {

Polynomial::Polynomial(std::vector<double> coefficients) : c_(std::move(coefficients)) {
  if (c_.empty()) c_.push_back(0.0);
}

double Polynomial::value(double t) const {
  double v = 0;
  for (auto it = c_.rbegin(); it != c_.rend(); ++it) v = v * t + *it;
  return v;
}

double Polynomial::derivative(double t) const {
  double v = 0;
  for (std::size_t k = c_.size() - 1; k >= 1; --k) v = v * t + static_cast<double>(k) * c_[k];
  return v;
}

double Polynomial::secondDerivative(double t) const {
  double v = 0;
  for (std::size_t k = c_.size() - 1; k >= 2; --k)
    v = v * t + static_cast<double>(k * (k - 1)) * c_[k];
  return v;
}

namespace {

// Every table: >= 2 points, as many values as abscissae, the abscissae strictly increasing.
void checkTable(const std::vector<double>& t, const std::vector<double>& f) {
  if (t.size() < 2 || f.size() != t.size())
    throw std::invalid_argument("table needs at least 2 points and as many values as abscissae");
  for (std::size_t k = 1; k < t.size(); ++k)
    if (!(t[k] > t[k - 1]))
      throw std::invalid_argument("table abscissae must increase strictly (point " + std::to_string(k + 1) + ")");
}

// The segment [t_k, t_k+1] holding x (at a knot, the one it starts; outside, the end ones).
std::size_t tableSegment(const std::vector<double>& t, double x) {
  auto it = std::upper_bound(t.begin(), t.end(), x);
  std::size_t k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - t.begin(), 1)) - 1;
  return std::min(k, t.size() - 2);
}

// A step no longer than half the shortest segment samples each one.
void tableFeature(const std::vector<double>& t, std::vector<TimeFeature>& out) {
  double shortest = INFINITY;
  for (std::size_t k = 1; k < t.size(); ++k) shortest = std::min(shortest, t[k] - t[k - 1]);
  out.push_back({t.front(), t.back(), 0.5 * shortest});
}

int sign(double x) { return (x > 0) - (x < 0); }

// The end slope of a PCHIP table: the three-point formula, zero where it leaves the end
// secant's sign, at most 3 secants where the secants change sign (SciPy's _edge_case).
double pchipEndSlope(double h0, double h1, double m0, double m1) {
  double d = ((2 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
  if (sign(d) != sign(m0)) d = 0;
  else if (sign(m0) != sign(m1) && std::abs(d) > 3 * std::abs(m0)) d = 3 * m0;
  return d;
}

}  // namespace

PiecewiseLinear::PiecewiseLinear(std::vector<double> t, std::vector<double> f) : t_(std::move(t)), f_(std::move(f)) {
  checkTable(t_, f_);
}

double PiecewiseLinear::derivative(double t) const {
  const std::size_t k = tableSegment(t_, t);
  return (f_[k + 1] - f_[k]) / (t_[k + 1] - t_[k]);
}

double PiecewiseLinear::value(double t) const {
  const std::size_t k = tableSegment(t_, t);
  return f_[k] + derivative(t) * (t - t_[k]);
}

void PiecewiseLinear::features(std::vector<TimeFeature>& out) const { tableFeature(t_, out); }

MonotoneCubic::MonotoneCubic(std::vector<double> t, std::vector<double> f) : t_(std::move(t)), f_(std::move(f)) {
  checkTable(t_, f_);
  const std::size_t n = t_.size();
  std::vector<double> h(n - 1), m(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) h[k] = t_[k + 1] - t_[k], m[k] = (f_[k + 1] - f_[k]) / h[k];
  d_.assign(n, m[0]);
  if (n == 2) return;  // a straight line
  for (std::size_t k = 1; k + 1 < n; ++k) {
    if (sign(m[k - 1]) * sign(m[k]) <= 0) {
      d_[k] = 0;  // a local extremum or a flat neighbour: the table's shape says flat
      continue;
    }
    const double w1 = 2 * h[k] + h[k - 1], w2 = h[k] + 2 * h[k - 1];
    d_[k] = (w1 + w2) / (w1 / m[k - 1] + w2 / m[k]);
  }
  d_[0] = pchipEndSlope(h[0], h[1], m[0], m[1]);
  d_[n - 1] = pchipEndSlope(h[n - 2], h[n - 3], m[n - 2], m[n - 3]);
}

double MonotoneCubic::value(double t) const {
  if (t < t_.front()) return f_.front() + d_.front() * (t - t_.front());
  if (t > t_.back()) return f_.back() + d_.back() * (t - t_.back());
  const std::size_t k = tableSegment(t_, t);
  const double h = t_[k + 1] - t_[k], s = (t - t_[k]) / h;
  const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s), h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
  return h00 * f_[k] + h10 * h * d_[k] + h01 * f_[k + 1] + h11 * h * d_[k + 1];
}

double MonotoneCubic::derivative(double t) const {
  if (t < t_.front()) return d_.front();
  if (t > t_.back()) return d_.back();
  const std::size_t k = tableSegment(t_, t);
  const double h = t_[k + 1] - t_[k], s = (t - t_[k]) / h;
  return 6 * s * (1 - s) * (f_[k + 1] - f_[k]) / h + (1 - s) * (1 - 3 * s) * d_[k] + s * (3 * s - 2) * d_[k + 1];
}

double MonotoneCubic::secondDerivative(double t) const {
  if (t < t_.front() || t > t_.back()) return 0.0;
  const std::size_t k = tableSegment(t_, t);
  const double h = t_[k + 1] - t_[k], s = (t - t_[k]) / h;
  return (6 * (1 - 2 * s) * (f_[k + 1] - f_[k]) / h + (6 * s - 4) * d_[k] + (6 * s - 2) * d_[k + 1]) / h;
}

void MonotoneCubic::features(std::vector<TimeFeature>& out) const { tableFeature(t_, out); }

CubicSpline::CubicSpline(std::vector<double> t, std::vector<double> f)
    : t_(std::move(t)), f_(std::move(f)) {
  checkTable(t_, f_);
  const std::size_t n = t_.size();
  // Natural spline: tridiagonal system for the knot curvatures, m_0 = m_{n-1} = 0.
  m_.assign(n, 0.0);
  if (n > 2) {
    std::vector<double> c(n, 0.0), d(n, 0.0);
    for (std::size_t k = 1; k + 1 < n; ++k) {
      const double h0 = t_[k] - t_[k - 1], h1 = t_[k + 1] - t_[k];
      const double a = h0, b = 2 * (h0 + h1), cc = h1;
      const double r = 6 * ((f_[k + 1] - f_[k]) / h1 - (f_[k] - f_[k - 1]) / h0);
      const double denom = b - a * c[k - 1];
      c[k] = cc / denom;
      d[k] = (r - a * d[k - 1]) / denom;
    }
    for (std::size_t k = n - 2; k >= 1; --k) m_[k] = d[k] - c[k] * m_[k + 1];
  }
}

std::size_t CubicSpline::segment(double t) const { return tableSegment(t_, t); }

double CubicSpline::value(double t) const {
  if (t < t_.front()) return f_.front() + derivative(t_.front()) * (t - t_.front());
  if (t > t_.back()) return f_.back() + derivative(t_.back()) * (t - t_.back());
  const std::size_t k = segment(t);
  const double h = t_[k + 1] - t_[k], a = (t_[k + 1] - t) / h, b = (t - t_[k]) / h;
  return a * f_[k] + b * f_[k + 1] + ((a * a * a - a) * m_[k] + (b * b * b - b) * m_[k + 1]) * h * h / 6;
}

double CubicSpline::derivative(double t) const {
  const double tc = std::clamp(t, t_.front(), t_.back());
  const std::size_t k = segment(tc);
  const double h = t_[k + 1] - t_[k], a = (t_[k + 1] - tc) / h, b = (tc - t_[k]) / h;
  return (f_[k + 1] - f_[k]) / h + ((1 - 3 * a * a) * m_[k] + (3 * b * b - 1) * m_[k + 1]) * h / 6;
}

double CubicSpline::secondDerivative(double t) const {
  if (t < t_.front() || t > t_.back()) return 0.0;
  const std::size_t k = segment(t);
  const double h = t_[k + 1] - t_[k], a = (t_[k + 1] - t) / h, b = (t - t_[k]) / h;
  return a * m_[k] + b * m_[k + 1];
}

SmoothStep::SmoothStep(double t0, double f0, double t1, double f1)
    : t0_(t0), f0_(f0), t1_(t1), f1_(f1) {
  if (!(t1 > t0)) throw std::invalid_argument("smooth step needs t1 > t0");
}

double SmoothStep::value(double t) const {
  if (t <= t0_) return f0_;
  if (t >= t1_) return f1_;
  const double s = (t - t0_) / (t1_ - t0_);
  return f0_ + (f1_ - f0_) * s * s * (3 - 2 * s);
}

double SmoothStep::derivative(double t) const {
  if (t <= t0_ || t >= t1_) return 0.0;
  const double h = t1_ - t0_, s = (t - t0_) / h;
  return (f1_ - f0_) * 6 * s * (1 - s) / h;
}

// The second derivative jumps at t0 and t1; it is taken right-continuous (t0 belongs to the
// ramp, t1 to the end) so that a restart exactly at a feature boundary starts with the
// accelerations of what follows (TimeFeature).
double SmoothStep::secondDerivative(double t) const {
  if (t < t0_ || t >= t1_) return 0.0;
  const double h = t1_ - t0_, s = (t - t0_) / h;
  return (f1_ - f0_) * 6 * (1 - 2 * s) / (h * h);
}

CosineBump::CosineBump(double x0, double length, double height) : x0_(x0), L_(length), h_(height) {
  if (!(length > 0)) throw std::invalid_argument("bump needs a positive length");
}

double CosineBump::value(double x) const {
  if (x <= x0_ || x >= x0_ + L_) return 0.0;
  return 0.5 * h_ * (1 - std::cos(2 * M_PI * (x - x0_) / L_));
}

double CosineBump::derivative(double x) const {
  if (x <= x0_ || x >= x0_ + L_) return 0.0;
  const double w = 2 * M_PI / L_;
  return 0.5 * h_ * w * std::sin(w * (x - x0_));
}

double CosineBump::secondDerivative(double x) const {  // right-continuous, as SmoothStep's
  if (x < x0_ || x >= x0_ + L_) return 0.0;
  const double w = 2 * M_PI / L_;
  return 0.5 * h_ * w * w * std::cos(w * (x - x0_));
}

Sine::Sine(double amplitude, double omega, double phase, double offset)
    : a_(amplitude), w_(omega), phi_(phase), c_(offset) {
  if (!std::isfinite(a_) || !std::isfinite(w_) || !std::isfinite(phi_) || !std::isfinite(c_))
    throw std::invalid_argument("sine needs finite amplitude, frequency, phase and offset");
}
double Sine::value(double t) const { return c_ + a_ * std::sin(w_ * t + phi_); }
double Sine::derivative(double t) const { return a_ * w_ * std::cos(w_ * t + phi_); }
double Sine::secondDerivative(double t) const { return -a_ * w_ * w_ * std::sin(w_ * t + phi_); }
// Twenty steps a period at the most; a zero frequency is a constant (no limit).
void Sine::features(std::vector<TimeFeature>& out) const {
  if (w_ != 0 && a_ != 0) out.push_back({-INFINITY, INFINITY, 2 * M_PI / std::abs(w_) / 20});
}

Chirp::Chirp(double amplitude, double f0, double f1, double duration, double start)
    : a_(amplitude), f0_(f0), f1_(f1), T_(duration), t0_(start) {
  if (!std::isfinite(a_) || !std::isfinite(f0_) || !std::isfinite(f1_) || !std::isfinite(t0_))
    throw std::invalid_argument("chirp needs finite amplitude, frequencies and start");
  if (!(f0_ >= 0) || !(f1_ >= 0)) throw std::invalid_argument("chirp frequencies must be >= 0 Hz");
  if (!(T_ > 0) || !std::isfinite(T_)) throw std::invalid_argument("chirp needs a positive, finite duration");
}
// d phase / dt = 2 pi f(tau), f(tau) = f0 + (f1 - f0) tau / T; d2 phase / dt2 = 2 pi (f1 - f0) / T.
double Chirp::value(double t) const { return inside(t) ? a_ * std::sin(phase(t - t0_)) : 0.0; }
double Chirp::derivative(double t) const {
  if (!inside(t)) return 0.0;
  const double tau = t - t0_, w = 2 * M_PI * (f0_ + (f1_ - f0_) * tau / T_);
  return a_ * w * std::cos(phase(tau));
}
double Chirp::secondDerivative(double t) const {
  if (!inside(t)) return 0.0;
  const double tau = t - t0_, w = 2 * M_PI * (f0_ + (f1_ - f0_) * tau / T_), dw = 2 * M_PI * (f1_ - f0_) / T_;
  return a_ * (dw * std::cos(phase(tau)) - w * w * std::sin(phase(tau)));
}
void Chirp::features(std::vector<TimeFeature>& out) const {
  const double fmax = std::max(f0_, f1_);
  out.push_back({t0_, t0_ + T_, fmax > 0 ? 1.0 / (20 * fmax) : T_ / 8});
}

TimeFunctionPtr constant(double value) { return std::make_shared<Polynomial>(std::vector{value}); }
TimeFunctionPtr linear(double value0, double rate) {
  return std::make_shared<Polynomial>(std::vector{value0, rate});
}

// A table: its knots bound the segments; a step no longer than half the shortest segment
// samples each one.
void CubicSpline::features(std::vector<TimeFeature>& out) const { tableFeature(t_, out); }

// A step or a bump: at least 8 steps across it.
void SmoothStep::features(std::vector<TimeFeature>& out) const { out.push_back({t0_, t1_, (t1_ - t0_) / 8}); }
void CosineBump::features(std::vector<TimeFeature>& out) const { out.push_back({x0_, x0_ + L_, L_ / 8}); }

}  // namespace odyn
