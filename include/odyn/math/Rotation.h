#pragma once
// Euler-parameter kinematics (Haug 1989 ch. 6; Nikravesh 1988 ch. 6).
#include "odyn/core/Types.h"

namespace odyn {

/// skew(a) b = a x b.
Mat3 skew(const Vec3& a);
/// Rotation matrix A(p) (body to global) of unit Euler parameters p.
Mat3 rotationMatrix(const Quat& p);
/// Hamilton product p*q, so that A(p*q) = A(p) A(q).
Quat quatMultiply(const Quat& p, const Quat& q);
/// Euler parameters of a rotation by |phi| about phi/|phi| (exact exponential map).
Quat quatFromRotationVector(const Vec3& phi);
/// Euler parameters of a rotation by angle (rad) about a unit axis.
Quat quatFromAxisAngle(const Vec3& axis, double angle);
/// Euler parameters of a proper rotation matrix (Shepperd's method), e0 >= 0.
Quat quatFromMatrix(const Mat3& A);
/// Rotation vector of a proper rotation matrix (logarithm map), angle in [0, pi].
Vec3 rotationVectorFromMatrix(const Mat3& A);
/// Advances p by a body-frame rotation increment dpi': A(p_new) = A(p) exp(skew(dpi')).
Quat applyBodyRotation(const Quat& p, const Vec3& dpi_body);
/// Orthonormal frame (columns f, g, h) whose third axis is h = z/|z|.
Mat3 frameFromZ(const Vec3& z);
/// Orthonormal frame with third axis along z and first axis along x made orthogonal to z.
Mat3 frameFromZX(const Vec3& z, const Vec3& x);
/// Roll phi, pitch theta, yaw psi of A = Rz(psi) Ry(theta) Rx(phi): the z-y'-x'' (yaw, then
/// pitch, then roll) sequence of ISO 8855 and SAE J670. phi, psi in (-pi, pi], theta in
/// [-pi/2, pi/2]; at theta = +-pi/2 (gimbal lock) roll is 0 and yaw takes the whole turn.
Vec3 rollPitchYaw(const Mat3& A);
/// Wraps an angle into (-pi, pi].
double wrapToPi(double angle);

}  // namespace odyn
