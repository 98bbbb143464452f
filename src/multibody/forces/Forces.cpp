// The force element library: each element computes its own loads from its markers.
#include <cmath>
#include <sstream>

#include "odyn/math/Rotation.h"
#include "odyn/multibody/Body.h"
#include "odyn/multibody/forces/Bushing.h"
#include "odyn/multibody/forces/Gravity.h"
#include "odyn/multibody/forces/PointLoads.h"
#include "odyn/multibody/forces/JointStop.h"
#include "odyn/multibody/forces/RotationalSpringDamper.h"
#include "odyn/multibody/forces/SpringDamper.h"
#include "odyn/elements/ElementRegistry.h"
#include "odyn/elements/ElementRegistry.h"
#include "odyn/elements/ElementDirectory.h"
#include "odyn/multibody/Body.h"
#include "odyn/multibody/Force.h"

namespace odyn {

namespace {
bool nonNegativeFinite(const Vec3& v) { return v.allFinite() && (v.array() >= 0).all(); }
}  // namespace

// ---- Gravity -------------------------------------------------------------------------------

Gravity::Gravity(std::string name, const Vec3& g) : Force(std::move(name)), g_(g) {}

void Gravity::resolveReferences(const ElementDirectory& model) {
  if (!g_.allFinite()) fail("gravity vector is not finite");
  bodies_.clear();
  for (const auto& b : model.bodies())
    if (!b->isGround()) bodies_.push_back(b.get());
}

void Gravity::addForces(const KinematicsView& kin, double, ForceAccumulator& acc) const {
  for (const Body* b : bodies_) {
    const BodyKinematics& k = kin.of(*b);
    acc.addForceAtPoint(k, Vec3::Zero(), b->mass() * g_);
  }
}

double Gravity::potentialEnergy(const KinematicsView& kin, double) const {
  double V = 0;
  for (const Body* b : bodies_) V -= b->mass() * g_.dot(kin.of(*b).r);
  return V;
}

// ---- SpringDamper --------------------------------------------------------------------------

SpringDamper::SpringDamper(std::string name, MarkerRef markerI, MarkerRef markerJ,
                           SpringDamperParameters parameters)
    : MarkerPairForce(std::move(name), std::move(markerI), std::move(markerJ)),
      p_(std::move(parameters)) {}

void SpringDamper::initialize() {
  if (!std::isfinite(p_.stiffness) || p_.stiffness < 0) fail("stiffness must be >= 0 N/m");
  if (!std::isfinite(p_.damping) || p_.damping < 0) fail("damping must be >= 0 N s/m");
  if (!std::isfinite(p_.freeLength) || p_.freeLength < 0) fail("free length must be >= 0 m");
}

std::string SpringDamper::dataWarning() const {
  if (p_.stiffness > 0 && p_.freeLength == 0)
    return "free length 0 m with stiffness " + (std::ostringstream() << p_.stiffness).str() +
           " N/m: the spring pulls its markers together (give free_length unless that is meant)";
  return "";
}

SpringDamper::Values SpringDamper::values(const KinematicsView& kin, double t) const {
  const BodyKinematics &ki = kin.of(*markerI().body), &kj = kin.of(*markerJ().body);
  const Vec3 d = kj.pointPosition(markerJ().point) - ki.pointPosition(markerI().point);
  const Vec3 dd = kj.pointVelocity(markerJ().point) - ki.pointVelocity(markerI().point);
  Values v;
  v.length = d.norm();
  v.rate = v.length > 0 ? d.dot(dd) / v.length : 0.0;
  double c = p_.damping;
  if (p_.compressionDamping >= 0)
    c = p_.compressionDamping + (p_.damping - p_.compressionDamping) * 0.5 * (1 + std::tanh(v.rate / 0.005));
  v.tension = p_.stiffness * (v.length - p_.freeLength) + c * v.rate;
  if (p_.springTable) v.tension += p_.springTable->value(v.length);
  if (p_.damperTable) v.tension += p_.damperTable->value(v.rate);
  if (p_.actuator) v.tension += p_.actuator->value(t);
  return v;
}

void SpringDamper::addForces(const KinematicsView& kin, double t, ForceAccumulator& acc) const {
  const BodyKinematics &ki = kin.of(*markerI().body), &kj = kin.of(*markerJ().body);
  const Vec3 d = kj.pointPosition(markerJ().point) - ki.pointPosition(markerI().point);
  const double L = d.norm();
  // Coincident points have no line of action; the element then carries no load.
  if (!(L > 1e-12)) return;
  const Vec3 u = d / L;
  const double f = values(kin, t).tension;
  acc.addForceAtPoint(ki, markerI().point, f * u);
  acc.addForceAtPoint(kj, markerJ().point, -f * u);
}

double SpringDamper::potentialEnergy(const KinematicsView& kin, double t) const {
  const double e = values(kin, t).length - p_.freeLength;
  return 0.5 * p_.stiffness * e * e;
}

// ---- RotationalSpringDamper ----------------------------------------------------------------

RotationalSpringDamper::RotationalSpringDamper(std::string name, MarkerRef markerI,
                                               MarkerRef markerJ, double stiffness,
                                               double damping, double freeAngle)
    : MarkerPairForce(std::move(name), std::move(markerI), std::move(markerJ)),
      k_(stiffness), c_(damping), theta0_(freeAngle) {}

void RotationalSpringDamper::initialize() {
  if (!std::isfinite(k_) || k_ < 0) fail("stiffness must be >= 0 N m/rad");
  if (!std::isfinite(c_) || c_ < 0) fail("damping must be >= 0 N m s/rad");
  requireRotating(markerI());
  requireRotating(markerJ());
}

double RotationalSpringDamper::deflection(const KinematicsView& kin) const {
  const BodyKinematics &ki = kin.of(*markerI().body), &kj = kin.of(*markerJ().body);
  const Vec3 fI = ki.A * markerI().axisF(), gI = ki.A * markerI().axisG();
  const Vec3 fJ = kj.A * markerJ().axisF();
  return wrapToPi(std::atan2(gI.dot(fJ), fI.dot(fJ)) - theta0_);
}

void RotationalSpringDamper::addForces(const KinematicsView& kin, double,
                                       ForceAccumulator& acc) const {
  const BodyKinematics &ki = kin.of(*markerI().body), &kj = kin.of(*markerJ().body);
  const Vec3 h = ki.A * markerI().axisH();
  const double rate = h.dot(kj.omegaGlobal() - ki.omegaGlobal());
  const double T = -k_ * deflection(kin) - c_ * rate;
  acc.addTorqueGlobal(kj, T * h);
  acc.addTorqueGlobal(ki, -T * h);
}

double RotationalSpringDamper::potentialEnergy(const KinematicsView& kin, double) const {
  const double e = deflection(kin);
  return 0.5 * k_ * e * e;
}

// ---- Bushing -------------------------------------------------------------------------------

Bushing::Bushing(std::string name, MarkerRef markerI, MarkerRef markerJ,
                 BushingParameters parameters)
    : MarkerPairForce(std::move(name), std::move(markerI), std::move(markerJ)), p_(parameters) {}

void Bushing::initialize() {
  if (!nonNegativeFinite(p_.translationalStiffness) || !nonNegativeFinite(p_.translationalDamping) ||
      !nonNegativeFinite(p_.rotationalStiffness) || !nonNegativeFinite(p_.rotationalDamping))
    fail("stiffness and damping components must be finite and >= 0");
  requireRotating(markerI());
  requireRotating(markerJ());
}

void Bushing::addForces(const KinematicsView& kin, double, ForceAccumulator& acc) const {
  const BodyKinematics &ki = kin.of(*markerI().body), &kj = kin.of(*markerJ().body);
  const Mat3 Fi = ki.A * markerI().frame, Fj = kj.A * markerJ().frame;  // marker -> global
  const Vec3 d = Fi.transpose() * (kj.pointPosition(markerJ().point) - ki.pointPosition(markerI().point));
  const Vec3 dd = Fi.transpose() * (kj.pointVelocity(markerJ().point) - ki.pointVelocity(markerI().point));
  const Vec3 theta = rotationVectorFromMatrix(Fi.transpose() * Fj);
  const Vec3 w = Fi.transpose() * (kj.omegaGlobal() - ki.omegaGlobal());
  const Vec3 F = -(p_.translationalStiffness.cwiseProduct(d) + p_.translationalDamping.cwiseProduct(dd));
  const Vec3 T = -(p_.rotationalStiffness.cwiseProduct(theta) + p_.rotationalDamping.cwiseProduct(w));
  const Vec3 Fg = Fi * F, Tg = Fi * T;
  acc.addForceAtPoint(kj, markerJ().point, Fg);
  acc.addTorqueGlobal(kj, Tg);
  // Reaction on body i acts at the same point P_J, so the pair is moment-balanced.
  const Vec3 PJ_in_i = ki.A.transpose() * (kj.pointPosition(markerJ().point) - ki.r);
  acc.addForceAtPoint(ki, PJ_in_i, -Fg);
  acc.addTorqueGlobal(ki, -Tg);
}

double Bushing::potentialEnergy(const KinematicsView& kin, double) const {
  const BodyKinematics &ki = kin.of(*markerI().body), &kj = kin.of(*markerJ().body);
  const Mat3 Fi = ki.A * markerI().frame, Fj = kj.A * markerJ().frame;
  const Vec3 d = Fi.transpose() * (kj.pointPosition(markerJ().point) - ki.pointPosition(markerI().point));
  const Vec3 theta = rotationVectorFromMatrix(Fi.transpose() * Fj);
  return 0.5 * (d.dot(p_.translationalStiffness.cwiseProduct(d)) +
                theta.dot(p_.rotationalStiffness.cwiseProduct(theta)));
}

// ---- Point loads ---------------------------------------------------------------------------

MarkerLoad::MarkerLoad(std::string name, MarkerRef marker, Vec3 direction, TimeFunctionPtr magnitude, LoadFrame frame)
    : Force(std::move(name)), ref_(std::move(marker)), direction_(direction), magnitude_(std::move(magnitude)),
      frame_(frame) {}

void MarkerLoad::resolveReferences(const ElementDirectory& model) { marker_ = &model.resolveMarker(ref_, *this); }

void MarkerLoad::initialize() {
  if (!direction_.allFinite()) fail("direction is not finite");
  if (!(direction_.norm() > 0)) fail("direction must not be zero");
  if (!magnitude_) fail("no magnitude function given");
}

void PointForce::addForces(const KinematicsView& kin, double t, ForceAccumulator& acc) const {
  const BodyKinematics& k = kin.of(*marker_->body);
  const Vec3 dir = frame_ == LoadFrame::Global ? direction_ : Vec3(k.A * marker_->frame * direction_);
  acc.addForceAtPoint(k, marker_->point, magnitude_->value(t) * dir);
}

void PointTorque::initialize() {
  MarkerLoad::initialize();
  requireRotating(*marker_);
}

void PointTorque::addForces(const KinematicsView& kin, double t, ForceAccumulator& acc) const {
  const BodyKinematics& k = kin.of(*marker_->body);
  const double m = magnitude_->value(t);
  if (frame_ == LoadFrame::Global)
    acc.addTorqueGlobal(k, m * direction_);
  else
    acc.addTorqueBody(k, m * (marker_->frame * direction_));
}

JointTorque::JointTorque(std::string name, MarkerRef markerI, MarkerRef markerJ,
                         TimeFunctionPtr torque)
    : MarkerPairForce(std::move(name), std::move(markerI), std::move(markerJ)),
      torque_(std::move(torque)) {}

void JointTorque::initialize() {
  if (!torque_) fail("no torque function given");
  requireRotating(markerI());
  requireRotating(markerJ());
}

void JointTorque::addForces(const KinematicsView& kin, double t, ForceAccumulator& acc) const {
  const BodyKinematics &ki = kin.of(*markerI().body), &kj = kin.of(*markerJ().body);
  const Vec3 T = torque_->value(t) * (ki.A * markerI().axisH());
  acc.addTorqueGlobal(kj, T);
  acc.addTorqueGlobal(ki, -T);
}

}  // namespace odyn

// ---- Model-file kinds ------------------------------------------------------------------
namespace odyn {

// The joint stop's entry (its own function: registerForceKinds stays readable).
static void addJointStopKind(ElementRegistry& r, const KeySpec& i, const KeySpec& j) {
  r.add({"forces", "joint_stop",
         "limits of a joint's angle about the markers' common z (or travel along i's z) as one-sided spring-dampers",
         {i, j, {"motion", KeyType::Text, "", "rotation", "rotation (rad, about z) or translation (m, along i's z)"},
          {"lower", KeyType::Number, "rad or m", "none", "lower limit (none: no lower stop)"},
          {"upper", KeyType::Number, "rad or m", "none", "upper limit (none: no upper stop)"},
          {"stiffness", KeyType::Number, "N m/rad or N/m", "", "per unit penetration^exponent"},
          {"damping", KeyType::Number, "N m s/rad or N s/m", "0", ""},
          {"exponent", KeyType::Number, "", "1", "of the penetration in the spring force, >= 1"},
          {"onset", KeyType::Number, "rad or m", "0", "penetration over which the damping fades in"}},
         [](const ElementInput& in) {
           JointStopParameters p;
           const std::string motion = in.text("motion");
           if (motion != "rotation" && motion != "translation")
             in.fail("motion", in.who() + ": motion must be rotation or translation, got '" + motion + "'");
           p.translation = motion == "translation";
           if (!in.has("lower") && !in.has("upper")) in.fail("upper", in.who() + ": give lower, upper or both");
           if (in.has("lower")) p.lower = in.number("lower");
           if (in.has("upper")) p.upper = in.number("upper");
           if (!p.translation && !in.has("lower")) p.lower = -M_PI;
           if (!p.translation && !in.has("upper")) p.upper = M_PI;
           p.stiffness = in.number("stiffness");
           p.damping = in.number("damping");
           p.exponent = in.number("exponent");
           p.onset = in.number("onset");
           const MarkerRef I = in.marker("i"), J = in.marker("j");
           return makeElement<JointStop>(in.name(), I, J, p);
         }});
}

void registerForceKinds(ElementRegistry& r) {
  const KeySpec i{"i", KeyType::Marker, "", "", "marker on the first body"};
  const KeySpec j{"j", KeyType::Marker, "", "", "marker on the second body"};
  const SpringDamperParameters sd;
  r.add({"forces", "spring_damper", "translational spring, damper and actuator between two points",
         {i, j, {"stiffness", KeyType::Number, "N/m", defaultText(sd.stiffness), "linear spring rate"},
          {"damping", KeyType::NumberOrMap, "N s/m", defaultText(sd.damping),
           "linear damping, or {rebound, compression} for a bilinear damper", {"rebound", "compression"}},
          {"free_length", KeyType::Number, "m", defaultText(sd.freeLength), "length at zero spring force"},
          {"spring_table", KeyType::Table, "m, N", "none", "spring force against length (cubic spline)", {"length", "force"}},
          {"damper_table", KeyType::Table, "m/s, N", "none", "damper force against velocity (cubic spline)", {"velocity", "force"}},
          {"actuator", KeyType::Function, "N", "none", "actuator tension against time (positive pulls together)"}},
         [](const ElementInput& in) {
           SpringDamperParameters p;
           p.stiffness = in.number("stiffness");
           if (in.isMap("damping")) {  // bilinear
             p.damping = in.number("damping", "rebound");
             p.compressionDamping = in.number("damping", "compression");
             if (!(p.compressionDamping >= 0)) in.fail("damping", in.who() + ": compression damping must be >= 0 N s/m");
           } else {
             p.damping = in.number("damping");
           }
           p.freeLength = in.number("free_length");
           if (in.has("spring_table")) p.springTable = in.spline("spring_table", "length", "force");
           if (in.has("damper_table")) p.damperTable = in.spline("damper_table", "velocity", "force");
           if (in.has("actuator")) p.actuator = in.function("actuator");
           const MarkerRef I = in.marker("i"), J = in.marker("j");
           return makeElement<SpringDamper>(in.name(), I, J, p);
         }});
  r.add({"forces", "rotational_spring_damper", "torsional spring and damper about the common z axis of two markers",
         {i, j, {"stiffness", KeyType::Number, "N m/rad", "0", ""}, {"damping", KeyType::Number, "N m s/rad", "0", ""},
          {"free_angle", KeyType::Number, "rad", "0", "angle at zero spring torque"}},
         [](const ElementInput& in) {
           const MarkerRef I = in.marker("i"), J = in.marker("j");
           return makeElement<RotationalSpringDamper>(in.name(), I, J, in.number("stiffness"), in.number("damping"), in.number("free_angle"));
         }});
  addJointStopKind(r, i, j);
  r.add({"forces", "bushing", "linear six-component bushing in marker i's frame",
         {i, j, {"stiffness", KeyType::Vector, "N/m", "[0, 0, 0]", "translational, along i's axes"},
          {"damping", KeyType::Vector, "N s/m", "[0, 0, 0]", ""},
          {"rotational_stiffness", KeyType::Vector, "N m/rad", "[0, 0, 0]", ""},
          {"rotational_damping", KeyType::Vector, "N m s/rad", "[0, 0, 0]", ""}},
         [](const ElementInput& in) {
           BushingParameters p;
           p.translationalStiffness = in.vec3("stiffness");
           p.translationalDamping = in.vec3("damping");
           p.rotationalStiffness = in.vec3("rotational_stiffness");
           p.rotationalDamping = in.vec3("rotational_damping");
           const MarkerRef I = in.marker("i"), J = in.marker("j");
           return makeElement<Bushing>(in.name(), I, J, p);
         }});
  auto pointLoad = [&](const char* kind, const char* summary, const char* unit, bool force) {
    r.add({"forces", kind, summary,
           {{"marker", KeyType::Marker, "", "", "where it acts"},
            {"direction", KeyType::Direction, "", "", "its direction (normalised)"},
            {"magnitude", KeyType::Function, unit, "", "against time"},
            {"frame", KeyType::Text, "", "global", "global or marker: the frame of direction"}},
           [force](const ElementInput& in) {
             const std::string frame = in.text("frame");
             if (frame != "global" && frame != "marker") in.fail("frame", in.who() + ": 'frame' must be global or marker");
             const LoadFrame lf = frame == "global" ? LoadFrame::Global : LoadFrame::Marker;
             const MarkerRef at = in.marker("marker");
             const Vec3 d = in.vec3("direction");
             if (force) return makeElement<PointForce>(in.name(), at, d, in.function("magnitude"), lf);
             else return makeElement<PointTorque>(in.name(), at, d, in.function("magnitude"), lf);
           }});
  };
  pointLoad("point_force", "a force of prescribed magnitude at a marker", "N", true);
  pointLoad("point_torque", "a torque of prescribed magnitude on a marker's body", "N m", false);
  r.add({"forces", "joint_torque", "torque about marker i's z axis: +T on body j, -T on body i",
         {i, j, {"torque", KeyType::Function, "N m", "", "T against time"}}, [](const ElementInput& in) {
           const MarkerRef I = in.marker("i"), J = in.marker("j");
           return makeElement<JointTorque>(in.name(), I, J, in.function("torque"));
         }});
}

}  // namespace odyn
