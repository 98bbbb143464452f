#include "odyn/system/Model.h"

#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "odyn/core/Error.h"
#include "odyn/math/Rotation.h"

namespace odyn {

Model::Model() { bodies_.push_back(std::unique_ptr<Body>(new Body(Body::GroundTag{}))); }

void Model::requireOpen() const {
  if (finalized_) throw Error("model is finalized; elements cannot be added any more");
}

void Model::checkName(const std::string& name) const {
  auto clash = [&](const PObject& o) { return o.name() == name; };
  if (name.empty()) throw ModelError("element", name, "name must not be empty");
  for (const auto& b : bodies_)
    if (clash(*b)) throw ModelError(std::string(b->kind()), name, "duplicate element name");
  for (const auto& c : constraints_)
    if (clash(*c)) throw ModelError(std::string(c->kind()), name, "duplicate element name");
  for (const auto& f : forces_)
    if (clash(*f)) throw ModelError(std::string(f->kind()), name, "duplicate element name");
  for (const auto& s : sensors_)
    if (clash(*s)) throw ModelError(std::string(s->kind()), name, "duplicate element name");
  for (const auto& e : powertrain_)
    if (clash(*e)) throw ModelError(std::string(e->kind()), name, "duplicate element name");
}

Body& Model::addBody(const std::string& name, const BodyProperties& properties) {
  requireOpen();
  checkName(name);
  if (name.find('.') != std::string::npos)
    throw ModelError("body", name, "body names must not contain '.'");
  return place(std::make_unique<Body>(name, properties));
}

Body& Model::addPointMass(const std::string& name, const PointMassProperties& properties) {
  requireOpen();
  checkName(name);
  if (name.find('.') != std::string::npos)
    throw ModelError("point_mass", name, "body names must not contain '.'");
  return place(std::make_unique<Body>(name, properties));
}

// Bodies take their coordinates and velocities in the order they are added.
Body& Model::place(std::unique_ptr<Body> body) {
  body->index_ = static_cast<int>(bodies_.size());
  body->coordinateOffset_ = numCoordinates_;
  body->velocityOffset_ = numVelocities_;
  numCoordinates_ += body->numCoordinates();
  numVelocities_ += body->numVelocities();
  if (body->rotates()) body->normalizationIndex_ = numRotating_++;
  bodies_.push_back(std::move(body));
  return *bodies_.back();
}

void Model::adopt(std::unique_ptr<Constraint> c) {
  requireOpen();
  checkName(c->name());
  constraints_.push_back(std::move(c));
}

void Model::adopt(std::unique_ptr<Force> f) {
  requireOpen();
  checkName(f->name());
  forces_.push_back(std::move(f));
}

void Model::adopt(std::unique_ptr<Sensor> s) {
  requireOpen();
  checkName(s->name());
  sensors_.push_back(std::move(s));
}

void Model::adopt(std::unique_ptr<PowertrainElement> e) {
  requireOpen();
  checkName(e->name());
  powertrain_.push_back(std::move(e));
}

void Model::adoptElement(std::unique_ptr<PObject> element) {
  PObject* raw = element.get();
  auto take = [&](auto* typed) {
    element.release();
    adopt(std::unique_ptr<std::remove_pointer_t<decltype(typed)>>(typed));
  };
  if (auto* c = dynamic_cast<Constraint*>(raw)) take(c);
  else if (auto* f = dynamic_cast<Force*>(raw)) take(f);
  else if (auto* s = dynamic_cast<Sensor*>(raw)) take(s);
  else if (auto* e = dynamic_cast<PowertrainElement*>(raw)) take(e);
  else throw std::logic_error("element '" + raw->name() + "' is neither a constraint, a force, a sensor nor a powertrain element");
}

const PObject* Model::findElement(const std::string& name) const {
  for (const auto& c : constraints_)
    if (c->name() == name) return c.get();
  for (const auto& f : forces_)
    if (f->name() == name) return f.get();
  for (const auto& s : sensors_)
    if (s->name() == name) return s.get();
  for (const auto& e : powertrain_)
    if (e->name() == name) return e.get();
  return nullptr;
}

Vec Model::initialPowertrainStates() const {
  Vec z = Vec::Zero(numPtStates_);
  for (const auto& e : powertrain_)
    if (e->numStates() > 0) e->initialStates(z.data() + e->stateOffset_);
  return z;
}

void Model::finalize() {
  requireOpen();
  // Index_initialize: rows of every constraint, in model order.
  rowOffsets_.clear();
  numEquations_ = 0;
  for (const auto& c : constraints_) {
    rowOffsets_.push_back(numEquations_);
    numEquations_ += c->numEquations();
  }
  // Mode slots of the elements that own discrete states.
  numModes_ = 0;
  auto assignModes = [&](PObject& o) {
    o.modeOffset_ = o.numModes() > 0 ? numModes_ : -1;
    numModes_ += o.numModes();
  };
  for (const auto& c : constraints_) assignModes(*c);
  for (const auto& f : forces_) assignModes(*f);
  for (const auto& s : sensors_) assignModes(*s);
  numPtStates_ = numPtRows_ = 0;
  for (const auto& e : powertrain_) {
    assignModes(*e);
    e->stateOffset_ = numPtStates_;
    e->rowOffset_ = numPtRows_;
    numPtStates_ += e->numStates();
    numPtRows_ += e->numRows();
  }
  // Resolve_Ref, then Initialize, each element in turn.
  for (const auto& c : constraints_) c->resolveReferences(*this);
  for (const auto& f : forces_) f->resolveReferences(*this);
  for (const auto& s : sensors_) s->resolveReferences(*this);
  for (const auto& e : powertrain_) e->resolveReferences(*this);
  for (const auto& b : bodies_) b->initialize();
  for (const auto& c : constraints_) c->initialize();
  for (const auto& f : forces_) f->initialize();
  for (const auto& s : sensors_) s->initialize();
  for (const auto& e : powertrain_) e->initialize();
  dataWarnings_.clear();
  const auto note = [&](const PObject& o) {
    const std::string w = o.dataWarning();
    if (!w.empty()) dataWarnings_.push_back(std::string(o.kind()) + " '" + o.name() + "': " + w);
  };
  for (const auto& b : bodies_) note(*b);
  for (const auto& c : constraints_) note(*c);
  for (const auto& f : forces_) note(*f);
  for (const auto& s : sensors_) note(*s);
  for (const auto& e : powertrain_) note(*e);
  finalized_ = true;
}

std::pair<const Constraint*, int> Model::rowOwner(int r) const {
  for (std::size_t c = constraints_.size(); c-- > 0;)
    if (rowOffsets_[c] <= r) return {constraints_[c].get(), r - rowOffsets_[c]};
  return {nullptr, -1};
}

const Body* Model::findBody(const std::string& name) const {
  for (const auto& b : bodies_)
    if (b->name() == name) return b.get();
  return nullptr;
}

Body* Model::findBody(const std::string& name) {
  return const_cast<Body*>(static_cast<const Model&>(*this).findBody(name));
}

const Marker& Model::resolveMarker(const MarkerRef& ref, const PObject& referrer) const {
  const Body* b = findBody(ref.body);
  if (!b)
    throw ModelError(std::string(referrer.kind()), referrer.name(),
                     "refers to body '" + ref.body + "', which does not exist");
  const Marker* m = b->findMarker(ref.marker);
  if (!m)
    throw ModelError(std::string(referrer.kind()), referrer.name(),
                     "refers to marker '" + ref.str() + "', but body '" + ref.body +
                         "' has no marker '" + ref.marker + "'");
  return *m;
}

Vec Model::initialCoordinates() const {
  Vec q(numCoordinates());
  for (const auto& b : bodies_) {
    if (b->isGround()) continue;
    q.segment<3>(b->coordinateOffset()) = b->properties().position;
    if (b->rotates()) q.segment<4>(b->coordinateOffset() + 3) = b->properties().orientation.normalized();
  }
  return q;
}

std::vector<int> Model::initialModes() const {
  std::vector<int> modes(static_cast<std::size_t>(numModes_), 0);
  for (const auto& c : constraints_)
    if (c->modeOffset() >= 0) c->initialModes(&modes[static_cast<std::size_t>(c->modeOffset())]);
  for (const auto& f : forces_)
    if (f->modeOffset() >= 0) f->initialModes(&modes[static_cast<std::size_t>(f->modeOffset())]);
  for (const auto& e : powertrain_)
    if (e->modeOffset() >= 0) e->initialModes(&modes[static_cast<std::size_t>(e->modeOffset())]);
  chooseConstraintModes(modes);
  return modes;
}

// Constraints that track a multi-turn angle (couplers, screws) take their modes from the
// initial configuration: the revolution window centred on the initial angle.
void Model::chooseConstraintModes(std::vector<int>& modes) const {
  if (!finalized_) return;  // the joints are not resolved yet (and modes have no slots)
  bool any = false;
  for (const auto& c : constraints_) any = any || c->numSwitchingFunctions() > 0;
  if (!any) return;
  const Vec q = initialCoordinates();
  std::vector<BodyKinematics> kin(bodies_.size());
  for (const auto& b : bodies_) {
    BodyKinematics& k = kin[static_cast<std::size_t>(b->index())];
    k.body = b.get();
    k.ground = b->isGround();
    if (k.ground) continue;
    k.r = q.segment<3>(b->coordinateOffset());
    if (b->rotates()) k.A = rotationMatrix(q.segment<4>(b->coordinateOffset() + 3).normalized());
  }
  const ConstraintContext ctx{kin, modes};
  for (const auto& c : constraints_) c->chooseModes(ctx, modes);
}

Vec Model::initialVelocities() const {
  Vec v(numVelocities());
  for (const auto& b : bodies_) {
    if (b->isGround()) continue;
    v.segment<3>(b->velocityOffset()) = b->properties().velocity;
    if (b->rotates()) v.segment<3>(b->velocityOffset() + 3) = b->properties().angularVelocity;
  }
  return v;
}

void Model::addInputFeature(const TimeFeature& f) {
  if (finalized_) throw Error("input features must be declared before Model::finalize()");
  // An interval may be unbounded (a sine acts for ever); NaN bounds and reversed ones are errors.
  if (!(f.end >= f.start) || f.start == INFINITY || f.end == -INFINITY || !(f.maxStep > 0))
    throw Error("an input feature needs start <= end (either may be unbounded) and a positive maximum step");
  inputFeatures_.push_back(f);
}

}  // namespace odyn
