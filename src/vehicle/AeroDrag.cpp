#include "odyn/vehicle/AeroDrag.h"

#include <cmath>

#include "odyn/elements/ElementRegistry.h"
#include "odyn/elements/ElementDirectory.h"
#include "odyn/multibody/Body.h"
#include "odyn/multibody/Force.h"

namespace odyn {

AeroDrag::AeroDrag(std::string name, MarkerRef marker, AeroDragParameters p)
    : Force(std::move(name)), ref_(std::move(marker)), p_(p) {}

void AeroDrag::resolveReferences(const ElementDirectory& model) {
  m_ = &model.resolveMarker(ref_, *this);
  if (m_->body->isGround()) fail("the marker must be on the vehicle body, not on ground");
}

void AeroDrag::initialize() {
  if (!(p_.dragCoefficient >= 0) || !(p_.frontalArea >= 0) || !(p_.airDensity >= 0))
    fail("drag coefficient, frontal area and air density must be >= 0");
}

std::pair<Vec3, Vec3> AeroDrag::dragAndVelocity(const KinematicsView& kin) const {
  const BodyKinematics& b = kin.of(*m_->body);
  const Vec3 fx = b.A * m_->frame.col(0);
  Vec3 hx(fx.x(), fx.y(), 0.0);
  hx = hx.norm() > 0 ? Vec3(hx.normalized()) : Vec3::UnitX();
  const Vec3 v = b.pointVelocity(m_->point);
  const double vx = v.dot(hx);
  return {-0.5 * p_.airDensity * p_.dragCoefficient * p_.frontalArea * vx * std::abs(vx) * hx, v};
}

void AeroDrag::addForces(const KinematicsView& kin, double, ForceAccumulator& acc) const {
  acc.addForceAtPoint(kin.of(*m_->body), m_->point, dragAndVelocity(kin).first);
}

double AeroDrag::channelValue(const KinematicsView& kin, double, int k) const {
  const auto [F, v] = dragAndVelocity(kin);
  return k == 0 ? F.norm() : -F.dot(v);
}

}  // namespace odyn

// ---- Model-file kinds ------------------------------------------------------------------
namespace odyn {

void registerAeroDragKinds(ElementRegistry& r) {
  const AeroDragParameters d;
  r.add({"forces", "aero_drag", "aerodynamic drag -1/2 rho Cd A vx |vx| along the heading, at a marker",
         {{"marker", KeyType::Marker, "", "", "the centre of pressure, its x axis the heading"},
          {"drag_coefficient", KeyType::Number, "", defaultText(d.dragCoefficient), "Cd"},
          {"frontal_area", KeyType::Number, "m^2", defaultText(d.frontalArea), "A"},
          {"air_density", KeyType::Number, "kg/m^3", defaultText(d.airDensity), "rho"}},
         [](const ElementInput& in) {
           AeroDragParameters p;
           p.dragCoefficient = in.number("drag_coefficient");
           p.frontalArea = in.number("frontal_area");
           p.airDensity = in.number("air_density");
           return makeElement<AeroDrag>(in.name(), in.marker("marker"), p);
         }});
}

}  // namespace odyn
