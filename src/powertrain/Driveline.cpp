#include "odyn/powertrain/Driveline.h"

#include <cmath>

#include "odyn/core/Error.h"
#include "odyn/powertrain/LumpedVehicle.h"
#include "odyn/elements/ElementRegistry.h"
#include "odyn/elements/ElementDirectory.h"
#include "odyn/multibody/Body.h"
#include "odyn/multibody/Force.h"

namespace odyn {

namespace {
// The speed state of `element` at `port`, or a ModelError naming `referrer`.
int resolveSpeed(const ElementDirectory& m, const PowertrainElement& referrer, const std::string& element,
                 const std::string& port, const char* what = "shaft") {
  const PowertrainElement* e = findPowertrainElement(m, element);
  if (!e)
    throw ModelError(std::string(referrer.kind()), referrer.name(), std::string("refers to ") + what + " '" + element + "', which does not exist");
  const auto* src = dynamic_cast<const SpeedSource*>(e);
  if (!src)
    throw ModelError(std::string(referrer.kind()), referrer.name(),
                     "'" + element + "' is a " + std::string(e->kind()) + ", which has no shaft to connect to");
  return src->speedIndex(port);
}
}  // namespace

int resolveSpeedState(const ElementDirectory& m, const PowertrainElement& referrer, const std::string& element,
                      const std::string& port, const char* what) {
  return resolveSpeed(m, referrer, element, port, what);
}

Shaft::Shaft(std::string name, double inertia, double viscousLoss, double initialSpeed)
    : PowertrainElement(std::move(name)), J_(inertia), c_(viscousLoss), w0_(initialSpeed) {}

void Shaft::initialize() {
  if (!(J_ > 0) || !std::isfinite(J_)) fail("inertia must be positive, got " + std::to_string(J_) + " kg m^2");
  if (!(c_ >= 0)) fail("viscous loss must be >= 0 N m s");
}

void Shaft::computeRates(const PowertrainContext& ctx, RateAccumulator& f) const {
  f.add(stateIndex(0), -c_ * ctx.state(stateIndex(0)));
}

TorqueSource::TorqueSource(std::string name, std::string shaft, TimeFunctionPtr torque)
    : PowertrainElement(std::move(name)), shaftName_(std::move(shaft)), T_(std::move(torque)) {}

void TorqueSource::resolveReferences(const ElementDirectory& model) { index_ = resolveSpeed(model, *this, shaftName_, ""); }
void TorqueSource::initialize() {
  if (!T_) fail("no torque function given");
}
void TorqueSource::computeRates(const PowertrainContext& ctx, RateAccumulator& f) const { f.add(index_, T_->value(ctx.t)); }

GearTie::GearTie(std::string name, std::string input, std::string output, double ratio, double efficiency)
    : LossyTie(std::move(name), efficiency), inName_(std::move(input)), outName_(std::move(output)), ratio_(ratio) {}

void GearTie::resolveReferences(const ElementDirectory& model) {
  in_ = resolveSpeed(model, *this, inName_, "");
  out_ = resolveSpeed(model, *this, outName_, "");
}
void GearTie::initialize() {
  if (!(ratio_ > 0) || !std::isfinite(ratio_)) fail("ratio must be positive, got " + std::to_string(ratio_));
  if (in_ == out_) fail("input and output are the same shaft ('" + inName_ + "')");
  checkEfficiency();
}
void GearTie::writeRows(const PowertrainContext& ctx, PowertrainRowWriter& w) const {
  const double eta = efficiencyFactor(ctx);
  w.coefficient(0, in_, 1.0, 1.0);
  w.coefficient(0, out_, -ratio_, -eta * ratio_);
  w.gamma(0, 0.0);
  w.value(0, ctx.state(in_) - ratio_ * ctx.state(out_));
}

}  // namespace odyn

// ---- Model-file kinds ------------------------------------------------------------------
namespace odyn {

void registerDrivelineKinds(ElementRegistry& r) {
  r.add({"powertrain", "shaft", "a rotating inertia with viscous loss (one speed state)",
         {{"inertia", KeyType::Number, "kg m^2", "", ""},
          {"viscous_loss", KeyType::Number, "N m s/rad", "0", ""},
          {"initial_speed", KeyType::Number, "rad/s", "0", ""}},
         [](const ElementInput& in) {
           return makeElement<Shaft>(in.name(), in.number("inertia"), in.number("viscous_loss"), in.number("initial_speed"));
         }});
  r.add({"powertrain", "torque_source", "a prescribed torque on a shaft",
         {{"shaft", KeyType::Element, "", "", "the shaft it drives"},
          {"torque", KeyType::Function, "N m", "", "against time"}},
         [](const ElementInput& in) { return makeElement<TorqueSource>(in.name(), in.text("shaft"), in.function("torque")); }});
  r.add({"powertrain", "gear", "a fixed ratio between two shafts, input speed = ratio x output speed",
         {{"input", KeyType::Element, "", "", "input shaft"},
          {"output", KeyType::Element, "", "", "output shaft"},
          {"ratio", KeyType::Number, "", "", ""},
          {"efficiency", KeyType::Number, "", "1", "in the direction of power flow"}},
         [](const ElementInput& in) {
           return makeElement<GearTie>(in.name(), in.text("input"), in.text("output"), in.number("ratio"), in.number("efficiency"));
         }});
}

}  // namespace odyn
