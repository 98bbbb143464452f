#include "odyn/vehicle/Tire.h"

#include <algorithm>
#include <cmath>

#include "odyn/multibody/Body.h"
#include "odyn/system/Model.h"

namespace odyn {

Tire::Tire(std::string name, MarkerRef hub, TireParameters p)
    : Force(std::move(name)), ref_(std::move(hub)), p_(p) {}

void Tire::resolveReferences(const Model& model) {
  hub_ = &model.resolveMarker(ref_, *this);
  if (hub_->body->isGround()) fail("the hub marker must be on a wheel body, not on ground");
}

void Tire::initialize() {
  if (!(p_.freeRadius > 0)) fail("free radius must be positive");
  if (!(p_.verticalStiffness > 0)) fail("vertical stiffness must be positive");
  if (p_.verticalDamping < 0) fail("vertical damping must be >= 0");
  if (!(p_.lowSpeed > 0)) fail("low-speed threshold must be positive");
  if (!(p_.mf.FNOMIN > 0)) fail("FNOMIN must be positive");
  // A negative friction or rolling resistance would feed energy in (issue 18: accepted).
  if (!(p_.rollingResistance >= 0)) fail("rolling resistance must be >= 0, got " + std::to_string(p_.rollingResistance));
  if (!(p_.mf.LMUX >= 0) || !(p_.mf.LMUY >= 0))
    fail("friction scaling LMUX, LMUY (and road_mu) must be >= 0, got " + std::to_string(p_.mf.LMUX) + ", " +
         std::to_string(p_.mf.LMUY));
  if (!std::isfinite(p_.roadHeight)) fail("road height must be finite");
}

Tire::Contact Tire::contact(const KinematicsView& kin) const {
  Contact c;
  const BodyKinematics& w = kin.of(*hub_->body);
  const Vec3 C = w.pointPosition(hub_->point);
  const Vec3 a = (w.A * hub_->axisH()).normalized();  // spin axis
  // The road under the wheel centre: its height and normal (from the profile's slope in x).
  double roadZ = p_.roadHeight;
  Vec3 n = Vec3::UnitZ();
  if (p_.roadProfile) {
    roadZ += p_.roadProfile->value(C.x());
    n = Vec3(-p_.roadProfile->derivative(C.x()), 0.0, 1.0).normalized();
  }
  c.normal = n;
  // Downward direction in the wheel plane, towards the road.
  Vec3 d = n - n.dot(a) * a;
  if (d.norm() < 1e-9) return c;  // wheel lying flat: no rolling contact
  d.normalize();
  const double height = (C - Vec3(C.x(), C.y(), roadZ)).dot(n);  // above the road's tangent plane
  c.rho = height / d.dot(n);
  c.deflection = p_.freeRadius - c.rho;
  if (!(c.deflection > 0)) return c;
  c.point = C - c.rho * d;
  const Vec3 xc = forward(a, n), yc = n.cross(xc);
  const Vec3 vC = w.pointVelocity(hub_->point);
  const Vec3 vP = vC + w.omegaGlobal().cross(c.point - C);  // material point at the contact
  const double deflectionRate = -vC.dot(n) / d.dot(n);
  c.Fz = std::max(0.0, p_.verticalStiffness * c.deflection + p_.verticalDamping * deflectionRate);
  if (c.Fz == 0.0) return c;
  c.inContact = true;
  const double Vcx = vC.dot(xc), Vcy = vC.dot(yc), Vsx = vP.dot(xc);
  const double Vref = std::max(std::abs(Vcx), p_.lowSpeed);
  c.kappa = -Vsx / Vref;
  c.alpha = std::atan(Vcy / Vref);
  const double fade = std::min(1.0, std::abs(Vcx) / p_.lowSpeed);
  const double sideSign = p_.mirrored ? -1.0 : 1.0;
  const double direction = std::clamp(Vcx / p_.lowSpeed, -1.0, 1.0);
  const SlipForces f = magicFormula(p_.mf, c.Fz, c.kappa, sideSign * c.alpha, fade * fade, direction);
  c.Fx = f.Fx;
  c.Fy = sideSign * f.Fy;
  c.Mz = sideSign * f.Mz;
  return c;
}

void Tire::addForces(const KinematicsView& kin, double, ForceAccumulator& acc) const {
  const Contact c = contact(kin);
  if (!c.inContact) return;
  const BodyKinematics& w = kin.of(*hub_->body);
  const Vec3 a = (w.A * hub_->axisH()).normalized(), n = c.normal;
  const Vec3 xc = forward(a, n), yc = n.cross(xc);
  const Vec3 F = c.Fx * xc + c.Fy * yc + c.Fz * n;
  acc.addForceAtPoint(w, w.A.transpose() * (c.point - w.r), F);
  acc.addTorqueGlobal(w, c.Mz * n);  // aligning moment about the road normal
  // Rolling resistance opposes the spin about the axle.
  const double spin = (w.omegaGlobal()).dot(a);
  acc.addTorqueGlobal(w, -p_.rollingResistance * c.Fz * c.rho * std::tanh(spin / 0.5) * a);
}

std::optional<std::pair<const Body*, Vec3>> Tire::rollingSpin(const KinematicsView& kin, const Vec3& velocity) const {
  const Contact c = contact(kin);
  if (!(c.rho > 0)) return std::nullopt;
  const BodyKinematics& w = kin.of(*hub_->body);
  const Vec3 a = (w.A * hub_->axisH()).normalized();
  const Vec3 xc = forward(a, c.normal);
  // Zero slip: the contact point's material velocity vanishes, omega x (-rho d) = -V_x xc.
  return std::pair<const Body*, Vec3>{hub_->body, (velocity.dot(xc) / c.rho) * a};
}

double Tire::potentialEnergy(const KinematicsView& kin, double) const {
  const Contact c = contact(kin);
  return c.deflection > 0 ? 0.5 * p_.verticalStiffness * c.deflection * c.deflection : 0.0;
}

}  // namespace odyn
