#include "odyn/vehicle/Tire.h"

#include <algorithm>
#include <cmath>

#include "odyn/multibody/Body.h"
#include "odyn/core/Error.h"
#include "odyn/elements/ElementRegistry.h"
#include "odyn/elements/ElementDirectory.h"
#include "odyn/multibody/Body.h"
#include "odyn/multibody/Force.h"
#include "odyn/vehicle/TirFile.h"

namespace odyn {

Tire::Tire(std::string name, MarkerRef hub, TireParameters p)
    : Force(std::move(name)), ref_(std::move(hub)), p_(p) {}

void Tire::resolveReferences(const ElementDirectory& model) {
  hub_ = &model.resolveMarker(ref_, *this);
  if (hub_->body->isGround()) fail("the hub marker must be on a wheel body, not on ground");
}

std::vector<BodyShape> Tire::visualShapes() const {
  VisualShape s;
  s.type = VisualShape::Type::Cylinder;
  s.size = Vec3(p_.freeRadius, p_.freeRadius, p_.width);
  s.position = hub_->point;
  s.axes = hub_->frame;
  s.color = Vec3(0.08, 0.08, 0.09);
  return {{hub_->body, s}};
}

void Tire::initialize() {
  if (!(p_.freeRadius > 0)) fail("free radius must be positive");
  if (!(p_.width > 0)) fail("width must be positive");
  requireRotating(*hub_);
  if (!(p_.verticalStiffness > 0)) fail("vertical stiffness must be positive");
  if (p_.verticalDamping < 0) fail("vertical damping must be >= 0");
  if (!(p_.lowSpeed > 0)) fail("low-speed threshold must be positive");
  if (!(p_.mf.FNOMIN > 0)) fail("FNOMIN must be positive");
  // A negative friction or rolling resistance would feed energy in (issue 18: accepted).
  if (!(p_.mf.QSY1 >= 0)) fail("rolling resistance (QSY1) must be >= 0, got " + std::to_string(p_.mf.QSY1));
  if (!(p_.mf.LMUX >= 0) || !(p_.mf.LMUY >= 0))
    fail("friction scaling LMUX, LMUY (and road_mu) must be >= 0, got " + std::to_string(p_.mf.LMUX) + ", " +
         std::to_string(p_.mf.LMUY));
  if (!std::isfinite(p_.roadHeight)) fail("road height must be finite");
  if (p_.mf.NOMPRES > 0 && !(p_.mf.INFLPRES > 0))
    fail("the inflation pressure must be given (INFLPRES or inflation_pressure) and positive, Pa");
  // Scalings the formula divides by or takes as a load: zero or negative gives no tire.
  if (!(p_.mf.LFZO > 0) || !(p_.mf.LCX > 0) || !(p_.mf.LCY > 0))
    fail("scaling factors LFZO, LCX, LCY must be > 0, got " + std::to_string(p_.mf.LFZO) + ", " + std::to_string(p_.mf.LCX) +
         ", " + std::to_string(p_.mf.LCY));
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
  // Inclination (ISO): the wheel plane turned about the contact x axis, sin(gamma) = the
  // tire's left-pointing spin axis along the road normal (the top leaning right is positive).
  const Vec3 left = p_.spinAxisRight ? Vec3(-a) : a;
  c.gamma = std::asin(std::clamp(left.dot(n), -1.0, 1.0));
  const double fade = std::min(1.0, std::abs(Vcx) / p_.lowSpeed);
  const double sideSign = p_.mirrored ? -1.0 : 1.0;  // mirrored data: alpha, gamma, Fy, Mz, Mx change sign
  const double direction = std::clamp(Vcx / p_.lowSpeed, -1.0, 1.0);
  const double gammaData = sideSign * c.gamma;
  const SlipForces f = magicFormula(p_.mf, c.Fz, c.kappa, sideSign * c.alpha, fade * fade, direction, gammaData);
  c.Fx = f.Fx;
  c.Fy = sideSign * f.Fy;
  c.Mz = sideSign * f.Mz;
  c.Mx = sideSign * overturningMoment(p_.mf, c.Fz, f.Fy, gammaData);
  c.My = rollingResistanceMoment(p_.mf, c.Fz, f.Fx, gammaData, Vcx);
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
  acc.addTorqueGlobal(w, c.Mz * n);   // aligning moment about the road normal
  acc.addTorqueGlobal(w, c.Mx * xc);  // overturning moment about the contact x axis
  // Rolling resistance (M_y < 0 rolling forwards) opposes the spin about the axle, smoothed
  // through zero spin.
  const double spin = (w.omegaGlobal()).dot(a);
  acc.addTorqueGlobal(w, c.My * std::tanh(spin / 0.5) * a);
}

std::optional<std::pair<const Body*, Vec3>> Tire::rollingSpin(const KinematicsView& kin, const Vec3& velocity) const {
  const Contact c = contact(kin);
  if (!(c.rho > 0)) return std::nullopt;
  const BodyKinematics& w = kin.of(*hub_->body);
  const Vec3 a = (w.A * hub_->axisH()).normalized();
  const Vec3 xc = forward(a, c.normal);
  // A tire whose forward direction points against the car's motion has its spin axis the
  // wrong way round (a right-side hub, z pointing right, without spin_axis: right): its slip,
  // rolling resistance and ply steer would all act backwards, silently.
  if (velocity.dot(xc) < -0.5 * velocity.norm())
    fail("rolls backwards at the rolling start: its forward direction (spin axis x road normal) points against the "
         "car's velocity; a hub whose z axis points to the vehicle's right needs spin_axis: right "
         "(or the car starts backwards, initial_speed < 0, which a rolling start does not support)");
  // Zero slip: the contact point's material velocity vanishes, omega x (-rho d) = -V_x xc.
  // With omega = s a that is s (a x n) = (V_x / rho) xc, and a x n is -xc for a hub whose
  // axis points right (forward() turns it round).
  const double s = (p_.spinAxisRight ? -1.0 : 1.0) * velocity.dot(xc) / c.rho;
  return std::pair<const Body*, Vec3>{hub_->body, s * a};
}

double Tire::potentialEnergy(const KinematicsView& kin, double) const {
  const Contact c = contact(kin);
  return c.deflection > 0 ? 0.5 * p_.verticalStiffness * c.deflection * c.deflection : 0.0;
}

}  // namespace odyn

// ---- Model-file kinds ------------------------------------------------------------------
namespace odyn {

void registerTireKinds(ElementRegistry& r) {
  const TireParameters d;
  const char* fromTir = "; from the TIR file when one is given";
  r.add({"forces", "tire", "Magic Formula tire on a flat or profiled road (docs/vehicle.md)",
         {{"hub", KeyType::Marker, "", "", "wheel-centre marker, its z axis the spin axis"},
          {"tir", KeyType::File, "", "none", "a TIR file (MF-Tyre 5.2/6.x coefficients); the keys below override it"},
          {"free_radius", KeyType::Number, "m", defaultText(d.freeRadius), std::string("unloaded radius") + fromTir},
          {"width", KeyType::Number, "m", defaultText(d.width), std::string("the tread width, drawn in animations only") + fromTir},
          {"vertical_stiffness", KeyType::Number, "N/m", defaultText(d.verticalStiffness), fromTir + 2},
          {"vertical_damping", KeyType::Number, "N s/m", defaultText(d.verticalDamping), fromTir + 2},
          {"rolling_resistance", KeyType::Number, "", defaultText(d.mf.QSY1), std::string("the coefficient QSY1 (times LMY)") + fromTir},
          {"inflation_pressure", KeyType::Number, "Pa", "none", "the tire pressure, overriding the TIR file INFLPRES (needs its NOMPRES)"},
          {"road_mu", KeyType::Number, "", "0.85", "peak friction at FNOMIN: sets LMUX, LMUY (a TIR file's own LMUX, LMUY must then be 1)"},
          {"low_speed", KeyType::Number, "m/s", defaultText(d.lowSpeed), "the slip reference speed floor; forces fade in below it"},
          {"road_height", KeyType::Number, "m", defaultText(d.roadHeight), "a flat road's height"},
          {"road_profile", KeyType::Profile, "m", "none", "road height above road_height against global x"},
          {"side", KeyType::Side, "", "left", "the vehicle side (mirrors the data when they are for the other)"},
          {"spin_axis", KeyType::Side, "", "left", "where the hub's z axis points: left (ISO) or right (a mirrored part)"}},
         [](const ElementInput& in) {
           TireParameters p;
           bool tirRightSide = false;
           if (in.has("tir")) {
             TirData data;
             try {
               data = readTirFile(in.path("tir"));
             } catch (const InputError& e) {
               in.fail("tir", in.who() + ": " + e.what());
             }
             p.mf = data.mf;
             if (data.unloadedRadius) p.freeRadius = *data.unloadedRadius;
             if (data.width) p.width = *data.width;
             tirRightSide = data.rightSide;
             if (in.has("road_mu")) {
               // road_mu sets the peak friction at FNOMIN through LMUX and LMUY: a file that
               // scales friction itself would be overridden without a word, so one or the other.
               if (p.mf.LMUX != 1.0 || p.mf.LMUY != 1.0)
                 in.fail("road_mu", in.who() + ": road_mu sets LMUX and LMUY, but the TIR file scales friction itself (LMUX = " +
                                        std::to_string(p.mf.LMUX) + ", LMUY = " + std::to_string(p.mf.LMUY) +
                                        "): give road_mu or the file's scaling, not both");
               const double mu = in.number("road_mu");
               p.mf.LMUX = mu / std::abs(p.mf.PDX1);
               p.mf.LMUY = mu / std::abs(p.mf.PDY1);
             }
             if (in.has("inflation_pressure")) {
               if (!(p.mf.NOMPRES > 0))
                 in.fail("inflation_pressure", in.who() + ": inflation_pressure needs the TIR file's NOMPRES");
               p.mf.INFLPRES = in.number("inflation_pressure");
             }
             // The vertical stiffness at the inflation pressure (MF 6.1: c_z0 (1 + PFZ1 dpi)).
             if (data.verticalStiffness)
               p.verticalStiffness = *data.verticalStiffness * (1 + data.verticalStiffnessPressureFactor * relativePressure(p.mf));
             if (data.verticalDamping) p.verticalDamping = *data.verticalDamping;
           } else {
             if (in.has("inflation_pressure")) in.fail("inflation_pressure", in.who() + ": inflation_pressure needs a TIR file with NOMPRES and pressure terms");
             p.mf = pacejka2006_205_60R15(in.number("road_mu"));
           }
           // Given keys override the TIR file; absent ones keep its values.
           if (in.has("free_radius")) p.freeRadius = in.number("free_radius");
           if (in.has("width")) p.width = in.number("width");
           if (in.has("vertical_stiffness")) p.verticalStiffness = in.number("vertical_stiffness");
           if (in.has("vertical_damping")) p.verticalDamping = in.number("vertical_damping");
           if (in.has("rolling_resistance")) p.mf.QSY1 = in.number("rolling_resistance");
           p.lowSpeed = in.number("low_speed");
           p.roadHeight = in.number("road_height");
           if (in.has("road_profile")) p.roadProfile = in.profile("road_profile");
           const std::string side = in.text("side");
           if (side != "left" && side != "right") in.fail("side", in.who() + ": side must be left or right, got '" + side + "'");
           p.mirrored = (side == "right") != tirRightSide;  // the data are mirrored when they are for the other side
           const std::string axis = in.text("spin_axis");
           if (axis != "left" && axis != "right")
             in.fail("spin_axis", in.who() + ": spin_axis must be left or right, got '" + axis + "'");
           p.spinAxisRight = axis == "right";
           return makeElement<Tire>(in.name(), in.marker("hub"), p);
         }});
}

}  // namespace odyn
