#pragma once
// Scalar functions of time for drivers and applied loads, with exact first and second
// derivatives (drivers need them for nu and gamma).
#include <cmath>
#include <memory>
#include <vector>

namespace odyn {

/// Where a function of time changes, for the step control: the integrators stop at `start`
/// and `end` (restarting there) and take no step longer than `maxStep` in between, so a
/// short input (a 50 ms bump, a step) is never stepped over.
struct TimeFeature {
  double start = 0, end = 0, maxStep = INFINITY;
};

class TimeFunction {
 public:
  virtual ~TimeFunction() = default;
  virtual double value(double t) const = 0;
  virtual double derivative(double t) const = 0;
  virtual double secondDerivative(double t) const = 0;
  /// Appends the intervals in which the function varies other than polynomially (none for
  /// a polynomial).
  virtual void features(std::vector<TimeFeature>& /*out*/) const {}
};
using TimeFunctionPtr = std::shared_ptr<const TimeFunction>;

/// A value set from outside between steps: an input of the stepping API or of an FMU
/// (model file: {input: name}). It is held constant over each step (zero-order hold), so
/// its derivatives are zero; the stepping API restarts the integrator wherever it changes.
class ExternalInput final : public TimeFunction {
 public:
  explicit ExternalInput(double initial = 0.0) : value_(initial), initial_(initial) {}
  double value(double) const override { return value_; }
  double derivative(double) const override { return 0.0; }
  double secondDerivative(double) const override { return 0.0; }
  void set(double v) { value_ = v; }
  double initial() const { return initial_; }

 private:
  double value_, initial_;
};

/// f(t) = c0 + c1 t + c2 t^2 + ... (a constant, a constant rate, a constant acceleration).
class Polynomial final : public TimeFunction {
 public:
  explicit Polynomial(std::vector<double> coefficients);
  double value(double t) const override;
  double derivative(double t) const override;
  double secondDerivative(double t) const override;

 private:
  std::vector<double> c_;
};

/// Natural cubic spline through (t_k, f_k), C2-smooth inside the table; outside it the
/// function continues linearly with the end slope (natural spline: zero curvature there).
/// Throws std::invalid_argument unless there are >= 2 points with strictly increasing t.
class CubicSpline final : public TimeFunction {
 public:
  CubicSpline(std::vector<double> t, std::vector<double> f);
  double value(double t) const override;
  double derivative(double t) const override;
  double secondDerivative(double t) const override;
  void features(std::vector<TimeFeature>& out) const override;

 private:
  std::size_t segment(double t) const;
  std::vector<double> t_, f_, m_;  // m_: second derivatives at the knots
};

/// Straight lines between the points (t_k, f_k): C0, its derivative the secant of the
/// segment (at a knot, the next segment's), no curvature. Outside the table it continues
/// with the end segments' slopes, as the cubic spline does. For forces and targets; a
/// driver given one has an impulsive acceleration at every knot: give it a monotone table.
/// Throws std::invalid_argument unless there are >= 2 points with strictly increasing t.
class PiecewiseLinear final : public TimeFunction {
 public:
  PiecewiseLinear(std::vector<double> t, std::vector<double> f);
  double value(double t) const override;
  double derivative(double t) const override;
  double secondDerivative(double) const override { return 0.0; }
  void features(std::vector<TimeFeature>& out) const override;

 private:
  std::vector<double> t_, f_;
};

/// Monotone piecewise-cubic Hermite interpolation (Fritsch & Carlson 1980, with the slopes
/// of Fritsch & Butland 1984 as in SciPy's PCHIP): C1, no overshoot between the points (a
/// monotone table gives a monotone function, a flat stretch stays flat). Knot slopes: the
/// weighted harmonic mean of the neighbouring secants, 0 where they differ in sign; the end
/// slopes from the three-point formula, limited to keep the shape. Outside the table it
/// continues linearly with the end slopes. Throws as PiecewiseLinear.
class MonotoneCubic final : public TimeFunction {
 public:
  MonotoneCubic(std::vector<double> t, std::vector<double> f);
  double value(double t) const override;
  double derivative(double t) const override;
  double secondDerivative(double t) const override;
  void features(std::vector<TimeFeature>& out) const override;

 private:
  std::vector<double> t_, f_, d_;  // d_: slopes at the knots
};

/// Smooth step (ADAMS STEP, cubic): f0 for t <= t0, f1 for t >= t1, C1 in between.
class SmoothStep final : public TimeFunction {
 public:
  SmoothStep(double t0, double f0, double t1, double f1);
  double value(double t) const override;
  double derivative(double t) const override;
  double secondDerivative(double t) const override;
  void features(std::vector<TimeFeature>& out) const override;

 private:
  double t0_, f0_, t1_, f1_;
};

/// g(f(t)): a map (a table, g) of an input signal (f), with the chain rule for the
/// derivatives. Steering: the road-wheel angle from the handwheel angle through the steering
/// table (vehicle.md section 5).
class Composition final : public TimeFunction {
 public:
  Composition(TimeFunctionPtr outer, TimeFunctionPtr inner) : g_(std::move(outer)), f_(std::move(inner)) {}
  double value(double t) const override { return g_->value(f_->value(t)); }
  double derivative(double t) const override { return g_->derivative(f_->value(t)) * f_->derivative(t); }
  double secondDerivative(double t) const override {
    const double u = f_->value(t), du = f_->derivative(t);
    return g_->secondDerivative(u) * du * du + g_->derivative(u) * f_->secondDerivative(t);
  }
  /// The inner signal's features (the outer map is smooth in its argument).
  void features(std::vector<TimeFeature>& out) const override { f_->features(out); }

 private:
  TimeFunctionPtr g_, f_;
};

/// A single (1 - cos) bump of the given height and length starting at x0 (a pothole when the
/// height is negative); zero elsewhere, C1. Used as a road profile h(x).
class CosineBump final : public TimeFunction {
 public:
  CosineBump(double x0, double length, double height);
  double value(double x) const override;
  double derivative(double x) const override;
  double secondDerivative(double x) const override;
  void features(std::vector<TimeFeature>& out) const override;

 private:
  double x0_, L_, h_;
};

/// f(t) = offset + amplitude sin(omega t + phase): a harmonic input (a shaker, a driven
/// pivot, a sine steer). omega in rad/s. Features: a step no longer than a twentieth of the
/// period, so the input is resolved whatever the integrator's tolerance.
class Sine final : public TimeFunction {
 public:
  Sine(double amplitude, double omega, double phase = 0.0, double offset = 0.0);
  double value(double t) const override;
  double derivative(double t) const override;
  double secondDerivative(double t) const override;
  void features(std::vector<TimeFeature>& out) const override;

 private:
  double a_, w_, phi_, c_;
};

/// A linear chirp (swept sine) over [t0, t0 + T]: A sin(2 pi (f0 tau + (f1 - f0) tau^2 / (2 T)))
/// with tau = t - t0, its frequency rising (or falling) linearly from f0 to f1 Hz; zero
/// before t0 and after the sweep (it may end away from zero: the integrators stop and
/// restart at both ends). Features: the sweep's span, at most 20 steps a period of the
/// highest frequency. The input of a frequency-response test (ISO 7401's swept steer).
class Chirp final : public TimeFunction {
 public:
  Chirp(double amplitude, double f0, double f1, double duration, double start = 0.0);
  double value(double t) const override;
  double derivative(double t) const override;
  double secondDerivative(double t) const override;
  void features(std::vector<TimeFeature>& out) const override;

 private:
  bool inside(double t) const { return t >= t0_ && t <= t0_ + T_; }
  double phase(double tau) const { return 2 * M_PI * (f0_ * tau + 0.5 * (f1_ - f0_) * tau * tau / T_); }
  double a_, f0_, f1_, T_, t0_;
};

/// Convenience: a constant function.
TimeFunctionPtr constant(double value);
/// Convenience: value0 + rate * t.
TimeFunctionPtr linear(double value0, double rate);

}  // namespace odyn
