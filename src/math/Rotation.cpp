#include "odyn/math/Rotation.h"

#include <cmath>
#include <numbers>

namespace odyn {

Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

Mat3 rotationMatrix(const Quat& p) {
  const double e0 = p[0];
  const Vec3 e = p.tail<3>();
  return (2 * e0 * e0 - 1) * Mat3::Identity() + 2 * (e * e.transpose() + e0 * skew(e));
}

Quat quatMultiply(const Quat& p, const Quat& q) {
  Quat r;
  const Vec3 pe = p.tail<3>(), qe = q.tail<3>();
  r[0] = p[0] * q[0] - pe.dot(qe);
  r.tail<3>() = p[0] * qe + q[0] * pe + pe.cross(qe);
  return r;
}

Quat quatFromRotationVector(const Vec3& phi) {
  const double angle = phi.norm();
  Quat q;
  if (angle < 1e-8) {
    // Taylor expansion keeps the map smooth through zero.
    q[0] = 1 - angle * angle / 8;
    q.tail<3>() = 0.5 * (1 - angle * angle / 24) * phi;
  } else {
    q[0] = std::cos(angle / 2);
    q.tail<3>() = std::sin(angle / 2) / angle * phi;
  }
  return q;
}

Quat quatFromAxisAngle(const Vec3& axis, double angle) {
  return quatFromRotationVector(axis.normalized() * angle);
}

Quat quatFromMatrix(const Mat3& A) {
  Quat q;
  const double tr = A.trace();
  const double d[4] = {tr, A(0, 0), A(1, 1), A(2, 2)};
  int k = 0;
  for (int i = 1; i < 4; ++i)
    if (d[i] > d[k]) k = i;
  if (k == 0) {
    q[0] = 0.5 * std::sqrt(1 + tr);
    const double f = 0.25 / q[0];
    q[1] = (A(2, 1) - A(1, 2)) * f;
    q[2] = (A(0, 2) - A(2, 0)) * f;
    q[3] = (A(1, 0) - A(0, 1)) * f;
  } else {
    const int i = k - 1, j = (i + 1) % 3, l = (i + 2) % 3;
    const double s = 0.5 * std::sqrt(1 + 2 * A(i, i) - tr);
    const double f = 0.25 / s;
    q[1 + i] = s;
    q[0] = (A(l, j) - A(j, l)) * f;
    q[1 + j] = (A(j, i) + A(i, j)) * f;
    q[1 + l] = (A(l, i) + A(i, l)) * f;
  }
  if (q[0] < 0) q = -q;
  return q.normalized();
}

Vec3 rotationVectorFromMatrix(const Mat3& A) {
  const Quat q = quatFromMatrix(A);  // e0 >= 0, so the angle is in [0, pi]
  const double s = q.tail<3>().norm();
  if (s < 1e-12) return 2.0 * q.tail<3>();
  const double angle = 2.0 * std::atan2(s, q[0]);
  return angle / s * q.tail<3>();
}

Quat applyBodyRotation(const Quat& p, const Vec3& dpi_body) {
  return quatMultiply(p, quatFromRotationVector(dpi_body)).normalized();
}

Mat3 frameFromZ(const Vec3& z) {
  const Vec3 h = z.normalized();
  // Pick the global axis least aligned with h to build f.
  Vec3 ref = Vec3::UnitX();
  if (std::abs(h.x()) > 0.9) ref = Vec3::UnitY();
  return frameFromZX(h, ref);
}

Mat3 frameFromZX(const Vec3& z, const Vec3& x) {
  const Vec3 h = z.normalized();
  const Vec3 f = (x - x.dot(h) * h).normalized();
  Mat3 F;
  F.col(0) = f;
  F.col(1) = h.cross(f);
  F.col(2) = h;
  return F;
}

double wrapToPi(double angle) {
  constexpr double twoPi = 2 * std::numbers::pi;
  double a = std::fmod(angle + std::numbers::pi, twoPi);
  if (a <= 0) a += twoPi;
  return a - std::numbers::pi;
}

Vec3 rollPitchYaw(const Mat3& A) {
  // Pitch from atan2 rather than asin(-A(2,0)): as well conditioned near +-90 degrees as
  // anywhere else.
  const double cosPitch = std::hypot(A(2, 1), A(2, 2));
  const double pitch = std::atan2(-A(2, 0), cosPitch);
  if (cosPitch < 1e-12)  // gimbal lock: only yaw -+ roll is defined
    return Vec3(0.0, pitch, std::atan2(-A(0, 1), A(1, 1)));
  return Vec3(std::atan2(A(2, 1), A(2, 2)), pitch, std::atan2(A(1, 0), A(0, 0)));
}

}  // namespace odyn
