#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "TestSupport.h"
#include "odyn/math/Rotation.h"
#include "odyn/math/TimeFunction.h"

using namespace odyn;

TEST(Rotation, MatrixIsOrthonormalAndComposes) {
  std::mt19937 rng(1);
  for (int k = 0; k < 20; ++k) {
    const Quat p = test::randomQuat(rng), q = test::randomQuat(rng);
    const Mat3 A = rotationMatrix(p);
    EXPECT_LT((A.transpose() * A - Mat3::Identity()).norm(), 1e-14);
    EXPECT_NEAR(A.determinant(), 1.0, 1e-14);
    EXPECT_LT((rotationMatrix(quatMultiply(p, q)) - A * rotationMatrix(q)).norm(), 1e-14);
    EXPECT_LT((rotationMatrix(quatFromMatrix(A)) - A).norm(), 1e-13);
  }
}

TEST(Rotation, ExponentialAndLogarithmAreInverse) {
  std::mt19937 rng(2);
  for (int k = 0; k < 20; ++k) {
    const Vec3 phi = test::randomVec(rng, 1.7);
    const Vec3 back = rotationVectorFromMatrix(rotationMatrix(quatFromRotationVector(phi)));
    EXPECT_LT((back - phi).norm(), 1e-12);
  }
  // Small angles follow exp(skew(phi)) ~ I + skew(phi).
  const Vec3 small(1e-9, -2e-9, 3e-9);
  EXPECT_LT((rotationMatrix(quatFromRotationVector(small)) - (Mat3::Identity() + skew(small))).norm(), 1e-17);
}

// Roll, pitch, yaw recover the angles of A = Rz(yaw) Ry(pitch) Rx(roll), each built as an
// axis-angle rotation (independent of the extraction's formulas), and at gimbal lock the
// matrix they give is the same.
TEST(Rotation, RollPitchYawOfTheZYXSequence) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> turn(-3.1, 3.1), half(-1.55, 1.55);
  const auto compose = [](double roll, double pitch, double yaw) {
    return Mat3(rotationMatrix(quatFromAxisAngle(Vec3::UnitZ(), yaw)) * rotationMatrix(quatFromAxisAngle(Vec3::UnitY(), pitch)) *
                rotationMatrix(quatFromAxisAngle(Vec3::UnitX(), roll)));
  };
  for (int k = 0; k < 50; ++k) {
    const double roll = turn(rng), pitch = half(rng), yaw = turn(rng);
    const Vec3 rpy = rollPitchYaw(compose(roll, pitch, yaw));
    EXPECT_NEAR(rpy[0], roll, 1e-10);
    EXPECT_NEAR(rpy[1], pitch, 1e-12);
    EXPECT_NEAR(rpy[2], yaw, 1e-10);
  }
  for (const double pitch : {std::numbers::pi / 2, -std::numbers::pi / 2}) {
    const Mat3 A = compose(0.3, pitch, -1.1);
    const Vec3 rpy = rollPitchYaw(A);
    EXPECT_NEAR(rpy[0], 0.0, 0.0);
    EXPECT_LT((compose(rpy[0], rpy[1], rpy[2]) - A).norm(), 1e-9);
  }
}

TEST(Rotation, WrapToPi) {
  EXPECT_NEAR(wrapToPi(3 * std::numbers::pi / 2), -std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(wrapToPi(-7.0), -7.0 + 2 * std::numbers::pi, 1e-14);
  EXPECT_NEAR(wrapToPi(std::numbers::pi), std::numbers::pi, 1e-15);
}

TEST(TimeFunction, CubicSplineInterpolatesAndHasConsistentDerivatives) {
  // A natural spline reproduces a straight line exactly and a cubic's knot values.
  CubicSpline line({0, 1, 2.5, 4}, {1, 3, 6, 9});
  for (double t : {0.0, 0.3, 1.7, 3.9}) {
    EXPECT_NEAR(line.value(t), 1 + 2 * t, 1e-14);
    EXPECT_NEAR(line.derivative(t), 2, 1e-13);
    EXPECT_NEAR(line.secondDerivative(t), 0, 1e-12);
  }
  CubicSpline s({0, 0.5, 1.2, 2.0, 3.0}, {0, 1, -0.5, 2, 1});
  const double h = 1e-6;
  for (double t : {0.1, 0.7, 1.5, 2.5}) {
    EXPECT_NEAR(s.derivative(t), (s.value(t + h) - s.value(t - h)) / (2 * h), 1e-7);
    EXPECT_NEAR(s.secondDerivative(t), (s.derivative(t + h) - s.derivative(t - h)) / (2 * h), 1e-6);
  }
  EXPECT_NEAR(s.value(1.2), -0.5, 1e-15);
  EXPECT_THROW(CubicSpline({0, 1, 1}, {0, 1, 2}), std::invalid_argument);
}

TEST(TimeFunction, PolynomialAndSmoothStep) {
  Polynomial p({1, 2, 3});
  EXPECT_DOUBLE_EQ(p.value(2), 17);
  EXPECT_DOUBLE_EQ(p.derivative(2), 14);
  EXPECT_DOUBLE_EQ(p.secondDerivative(2), 6);
  SmoothStep st(1, 0, 3, 10);
  EXPECT_DOUBLE_EQ(st.value(0), 0);
  EXPECT_DOUBLE_EQ(st.value(2), 5);
  EXPECT_DOUBLE_EQ(st.value(4), 10);
  EXPECT_NEAR(st.derivative(2), 7.5, 1e-14);
}

TEST(TimeFunctions, CompositionFollowsTheChainRule) {
  // g(u) = table through (0,0), (1,2), (2,3); u(t) = smooth step 0 -> 2 over [0, 1].
  const Composition c(std::make_shared<CubicSpline>(std::vector{0.0, 1.0, 2.0}, std::vector{0.0, 2.0, 3.0}),
                      std::make_shared<SmoothStep>(0.0, 0.0, 1.0, 2.0));
  EXPECT_NEAR(c.value(1.0), 3.0, 1e-14);
  for (double t : {0.2, 0.4, 0.8}) {  // u(t) off the spline's knots
    const double e = 1e-6;
    EXPECT_NEAR(c.derivative(t), (c.value(t + e) - c.value(t - e)) / (2 * e), 1e-7) << t;
    EXPECT_NEAR(c.secondDerivative(t), (c.derivative(t + e) - c.derivative(t - e)) / (2 * e), 1e-5) << t;
  }
}

// Sine and chirp: values in closed form, derivatives against central differences, the
// chirp's instantaneous frequency (the phase's rate / 2 pi) rising linearly f0 -> f1, zero
// outside its sweep, and the step limits they give the integrators.
TEST(TimeFunctions, SineAndChirpHaveTheirDerivativesAndFeatures) {
  const Sine s(0.3, 4.0, 0.2, 1.5);
  EXPECT_NEAR(s.value(0.7), 1.5 + 0.3 * std::sin(4.0 * 0.7 + 0.2), 1e-15);
  const Chirp c(2.0, 0.5, 3.0, 4.0, 1.0);
  const double e = 1e-6;
  for (double t : {0.3, 1.2, 2.9, 4.6}) {
    EXPECT_NEAR(s.derivative(t), (s.value(t + e) - s.value(t - e)) / (2 * e), 1e-8) << t;
    EXPECT_NEAR(s.secondDerivative(t), (s.derivative(t + e) - s.derivative(t - e)) / (2 * e), 1e-7) << t;
    if (t < 1.0) continue;
    EXPECT_NEAR(c.derivative(t), (c.value(t + e) - c.value(t - e)) / (2 * e), 1e-7) << t;
    EXPECT_NEAR(c.secondDerivative(t), (c.derivative(t + e) - c.derivative(t - e)) / (2 * e), 1e-5) << t;
  }
  // tau = 2 (halfway): phase 2 pi (0.5 * 2 + 2.5 * 4 / 8) = 2 pi * 2.25, frequency 1.75 Hz.
  EXPECT_NEAR(c.value(3.0), 2.0 * std::sin(2 * M_PI * 2.25), 1e-13);
  EXPECT_NEAR(c.derivative(3.0), 2.0 * 2 * M_PI * 1.75 * std::cos(2 * M_PI * 2.25), 1e-12);
  EXPECT_EQ(c.value(0.5), 0.0);
  EXPECT_EQ(c.value(5.5), 0.0);
  std::vector<TimeFeature> f;
  c.features(f);
  s.features(f);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_DOUBLE_EQ(f[0].start, 1.0);
  EXPECT_DOUBLE_EQ(f[0].end, 5.0);
  EXPECT_NEAR(f[0].maxStep, 1.0 / 60, 1e-15);  // 20 steps a period at 3 Hz
  EXPECT_NEAR(f[1].maxStep, 2 * M_PI / 4.0 / 20, 1e-15);
  EXPECT_THROW(Chirp(1, 1, 2, 0), std::invalid_argument);
}

namespace {
// Central differences of f's value and derivative at t, against its derivatives.
void expectConsistentDerivatives(const TimeFunction& f, double t, double tol) {
  const double h = 1e-6;
  EXPECT_NEAR(f.derivative(t), (f.value(t + h) - f.value(t - h)) / (2 * h), tol) << "at t = " << t;
  EXPECT_NEAR(f.secondDerivative(t), (f.derivative(t + h) - f.derivative(t - h)) / (2 * h), 100 * tol) << "at t = " << t;
}
}  // namespace

TEST(TimeFunction, PiecewiseLinearTableIsTheSecantOfEachSegment) {
  PiecewiseLinear f({0, 1, 3}, {2, 4, 1});
  EXPECT_DOUBLE_EQ(f.value(0), 2);
  EXPECT_DOUBLE_EQ(f.value(0.25), 2.5);
  EXPECT_DOUBLE_EQ(f.value(1), 4);
  EXPECT_DOUBLE_EQ(f.value(2), 2.5);
  EXPECT_DOUBLE_EQ(f.derivative(0.5), 2);
  EXPECT_DOUBLE_EQ(f.derivative(1), -1.5);  // a knot: the next segment's slope
  EXPECT_DOUBLE_EQ(f.derivative(2.9), -1.5);
  EXPECT_DOUBLE_EQ(f.value(4), -0.5);   // continues with the end slope
  EXPECT_DOUBLE_EQ(f.value(-1), 0);
  EXPECT_EQ(f.secondDerivative(0.5), 0);
  for (double t : {0.3, 1.7, 2.5}) expectConsistentDerivatives(f, t, 1e-8);
  EXPECT_THROW(PiecewiseLinear({0, 0}, {1, 2}), std::invalid_argument);
}

// Against SciPy's PchipInterpolator (an independent implementation of the same method),
// values printed by /usr/bin/python3 with scipy 1.10: x = [0, .5, 1.5, 2, 3.5, 4],
// y = [0, .2, 1, 1.05, 3, 2.5], p(t), p'(t), p''(t).
TEST(TimeFunction, MonotoneCubicTableMatchesScipyPchip) {
  MonotoneCubic f({0, 0.5, 1.5, 2, 3.5, 4}, {0, 0.2, 1.0, 1.05, 3.0, 2.5});
  const double ref[][4] = {{0.1, 0.029638095238095238, 0.3253333333333333, 0.5638095238095238},
                           {0.5, 0.2, 0.5142857142857143, 2.4155844155844153},
                           {0.9, 0.539948051948052, 1.0379220779220777, 0.20259740259740244},
                           {1.7, 1.0215818181818181, 0.07236363636363644, -0.1536363636363639},
                           {2.6, 1.7715000000000005, 1.8525000000000003, 0.8666666666666663},
                           {3.9, 2.6528, -1.4639999999999995, -1.62}};
  for (const auto& r : ref) {
    EXPECT_NEAR(f.value(r[0]), r[1], 1e-13) << r[0];
    EXPECT_NEAR(f.derivative(r[0]), r[2], 1e-12) << r[0];
    EXPECT_NEAR(f.secondDerivative(r[0]), r[3], 1e-11) << r[0];
  }
  for (double t : {0.2, 1.1, 1.9, 2.8, 3.7}) expectConsistentDerivatives(f, t, 1e-7);
}

TEST(TimeFunction, MonotoneCubicTableNeitherOvershootsNorBreaksC1) {
  // A ramp and hold, where the cubic spline overshoots: the monotone table stays in [0, 1]
  // and flat where the data are flat, and its slope is continuous at every knot.
  const std::vector<double> t = {0, 1, 1.2, 3, 5}, v = {0, 0, 1, 1, 1};
  MonotoneCubic f(t, v);
  CubicSpline spline(t, v);
  double splineMax = 0;
  for (double x = 0; x <= 5; x += 0.001) {
    EXPECT_GE(f.value(x), -1e-15);
    EXPECT_LE(f.value(x), 1 + 1e-15);
    if (x > 1.2 || x < 1) {
      EXPECT_NEAR(f.derivative(x), 0.0, 1e-15) << x;
    }
    splineMax = std::max(splineMax, spline.value(x));
  }
  EXPECT_GT(splineMax, 1.05) << "the spline was expected to overshoot here";
  for (std::size_t k = 1; k + 1 < t.size(); ++k)
    EXPECT_NEAR(f.derivative(t[k] - 1e-12), f.derivative(t[k]), 1e-9) << "slope jumps at knot " << k;
  // Linear data are reproduced exactly.
  MonotoneCubic line({0, 1, 3, 4}, {1, 3, 7, 9});
  for (double x : {0.3, 1.5, 3.2}) EXPECT_NEAR(line.value(x), 1 + 2 * x, 1e-14);
}
