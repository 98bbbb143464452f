// Clutch actuator, wet clutch, ratio controller, variator and final drive (powertrain.md B4-B8).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "odyn/powertrain/Clutch.h"
#include "odyn/powertrain/Cvt.h"
#include "odyn/elements/ElementRegistry.h"
#include "odyn/elements/ElementDirectory.h"
#include "odyn/multibody/Body.h"
#include "odyn/multibody/Force.h"

namespace odyn {

namespace {
constexpr double kRadPerSecPerRpm = 2 * std::numbers::pi / 60;
}  // namespace

// ---- Clutch actuator ---------------------------------------------------------------------

ClutchActuator::ClutchActuator(std::string name, ClutchActuatorParameters p, std::string engine, std::string clutch)
    : PowertrainElement(std::move(name)), p_(p), engineName_(std::move(engine)), clutchName_(std::move(clutch)) {}

void ClutchActuator::resolveReferences(const ElementDirectory& model) {
  engineSpeed_ = resolveSpeedState(model, *this, engineName_, "", "engine");
  clutch_ = &require<LockableCoupling>(model, clutchName_, "clutch");
}
void ClutchActuator::initialize() {
  if (!(p_.timeConstant > 0)) fail("time constant must be positive");
  if (!(p_.maxPressure > 0)) fail("maximum pressure must be positive, got " + std::to_string(p_.maxPressure) + " Pa");
  if (!(p_.engageStartRpm >= 0)) fail("engagement start speed must be >= 0 rpm");
  if (!(p_.engageFullRpm > p_.engageStartRpm)) fail("full-engagement speed must exceed the start speed");
  if (!(p_.unlatchRpm >= 0)) fail("unlatch speed must be >= 0 rpm (0: never)");
  // Every element has resolved its references by now: the clutch must read this pressure.
  if (clutch_->pressureSource() != this)
    fail("clutch '" + clutchName_ + "' does not take its pressure from this actuator (give it actuator: " + name() + ")");
}
double ClutchActuator::command(const PowertrainContext& ctx) const {
  if (ctx.mode(modeOffset()) == 1) return p_.maxPressure;  // latched after the first lock
  const double s = (ctx.state(engineSpeed_) / kRadPerSecPerRpm - p_.engageStartRpm) / (p_.engageFullRpm - p_.engageStartRpm);
  return p_.maxPressure * std::clamp(s, 0.0, 1.0);
}
void ClutchActuator::onCouplingLocked(std::vector<int>& modes) const { modes[static_cast<std::size_t>(modeOffset())] = 1; }
double ClutchActuator::switchingFunction(const PowertrainContext& ctx, int) const {
  if (ctx.mode(modeOffset()) != 1) return 1.0;
  return ctx.state(engineSpeed_) / kRadPerSecPerRpm - p_.unlatchRpm;
}
std::string ClutchActuator::handleEvent(const PowertrainContext&, int, std::vector<int>& modes) const {
  modes[static_cast<std::size_t>(modeOffset())] = 0;
  return "unlatched: the engine below " + std::to_string(p_.unlatchRpm) + " rpm, the command follows its speed again";
}
void ClutchActuator::computeRates(const PowertrainContext& ctx, RateAccumulator& f) const {
  f.add(stateIndex(0), (command(ctx) - pressure(ctx)) / p_.timeConstant);
}

// ---- Wet clutch --------------------------------------------------------------------------

WetClutch::WetClutch(std::string name, WetClutchParameters p, std::string input, std::string output,
                     std::string inputPort, std::string outputPort)
    : FrictionCoupling(std::move(name)), p_(std::move(p)), inName_(std::move(input)), outName_(std::move(output)),
      inPort_(std::move(inputPort)), outPort_(std::move(outputPort)) {}

void WetClutch::resolveReferences(const ElementDirectory& model) {
  in_ = resolveSpeedState(model, *this, inName_, inPort_);
  out_ = resolveSpeedState(model, *this, outName_, outPort_);
  if (!p_.actuator.empty()) actuator_ = &require<PressureSource>(model, p_.actuator, "pressure source");
}

void WetClutch::initialize() {
  if (p_.faces <= 0) fail("number of friction faces must be positive, got " + std::to_string(p_.faces));
  if (!(p_.friction > 0)) fail("friction coefficient must be positive, got " + std::to_string(p_.friction));
  if (!(p_.outerRadius > p_.innerRadius && p_.innerRadius > 0))
    fail("radii must satisfy outer > inner > 0, got " + std::to_string(p_.outerRadius) + " and " + std::to_string(p_.innerRadius) + " m");
  if (actuator_ == nullptr && p_.fixedPressure < 0) fail("fixed pressure must be >= 0");
  if (in_ == out_) fail("input and output are the same shaft");
}

double WetClutch::area() const { return std::numbers::pi * (p_.outerRadius * p_.outerRadius - p_.innerRadius * p_.innerRadius); }
double WetClutch::meanRadius() const {
  const double o = p_.outerRadius, i = p_.innerRadius;
  return 2.0 / 3.0 * (o * o * o - i * i * i) / (o * o - i * i);
}
double WetClutch::capacity(const PowertrainContext& ctx) const {
  const double P = actuator_ ? std::max(actuator_->pressure(ctx), 0.0) : p_.fixedPressure;
  return p_.friction * p_.faces * P * area() * meanRadius();
}
double WetClutch::torque(const PowertrainContext& ctx) const {
  const int m = ctx.mode(modeOffset());
  if (m == FrictionCoupling::kLocked) return ctx.multiplier(rowIndex(0));
  return m == FrictionCoupling::kSlipForward ? capacity(ctx) : -capacity(ctx);
}

void WetClutch::computeRates(const PowertrainContext& ctx, RateAccumulator& f) const {
  if (locked(ctx)) return;
  const double T = torque(ctx);
  f.add(in_, -T);
  f.add(out_, T);
}

void WetClutch::onLock(std::vector<int>& modes) const {
  if (actuator_) actuator_->onCouplingLocked(modes);
}

std::string WetClutch::channelName(int k) const {
  static const char* const n[] = {"capacity", "torque", "slip", "locked", "applied_pressure"};
  return n[k];
}
std::string WetClutch::channelUnit(int k) const {
  static const char* const u[] = {"N m", "N m", "rad/s", "-", "Pa"};
  return u[k];
}
double WetClutch::channelValue(const PowertrainContext& ctx, int k) const {
  switch (k) {
    case 0: return capacity(ctx);
    case 1: return torque(ctx);
    case 2: return slip(ctx);
    case 3: return locked(ctx) ? 1.0 : 0.0;
    default: return actuator_ ? actuator_->pressure(ctx) : p_.fixedPressure;
  }
}

// ---- Ratio controller ----------------------------------------------------------------------

RatioControllerParameters defaultRatioController() {
  RatioControllerParameters p;
  p.targetSpeedRpm = LinearTable({0, .1, .2, .3, .4, .5, .6, .7, .8, .9, 1.0},
                                 {1200, 1300, 1500, 1800, 2100, 2500, 3000, 3500, 4200, 5000, 5800});
  return p;
}

RatioController::RatioController(std::string name, RatioControllerParameters p, std::string driver, std::string clutch,
                                 std::string variator)
    : PowertrainElement(std::move(name)), p_(std::move(p)), driverName_(std::move(driver)),
      clutchName_(std::move(clutch)), variatorName_(std::move(variator)) {}

void RatioController::resolveReferences(const ElementDirectory& model) {
  driver_ = &require<DriverCommand>(model, driverName_, "driver");
  clutch_ = &require<LockableCoupling>(model, clutchName_, "clutch");
  variator_ = &require<Variator>(model, variatorName_, "variator");
}
void RatioController::initialize() {
  if (!(p_.minRatio > 0 && p_.maxRatio > p_.minRatio))
    fail("ratio limits must satisfy 0 < min < max, got " + std::to_string(p_.minRatio) + " and " + std::to_string(p_.maxRatio));
  if (p_.targetSpeedRpm.x().empty()) fail("no target engine-speed line");
}
double RatioController::target(const PowertrainContext& ctx) const {
  const double ws = variator_->secondarySpeed(ctx);
  if (!clutch_->locked(ctx) || ws <= p_.minSecondarySpeed) return p_.maxRatio;
  const double wt = p_.targetSpeedRpm(driver_->pedal(ctx)) * kRadPerSecPerRpm;
  return std::clamp(wt / ws, p_.minRatio, p_.maxRatio);
}

// ---- Variator ------------------------------------------------------------------------------

Variator::Variator(std::string name, VariatorParameters p) : LossyTie(std::move(name), p.efficiency), p_(std::move(p)) {}

void Variator::resolveReferences(const ElementDirectory& model) {
  if (!p_.controller.empty()) controller_ = &require<RatioController>(model, p_.controller, "ratio controller");
}
void Variator::initialize() {
  if (!(p_.primaryInertia > 0) || !(p_.secondaryInertia > 0)) fail("pulley inertias must be positive");
  if (!(p_.timeConstant > 0)) fail("ratio time constant must be positive");
  if (!(p_.efficiency > 0 && p_.efficiency <= 1)) fail("efficiency must be in (0, 1], got " + std::to_string(p_.efficiency));
  if (!(p_.minRatio > 0 && p_.maxRatio > p_.minRatio)) fail("ratio limits must satisfy 0 < min < max");
  if (p_.initialRatio < p_.minRatio || p_.initialRatio > p_.maxRatio)
    fail("initial ratio " + std::to_string(p_.initialRatio) + " is outside the limits [" + std::to_string(p_.minRatio) +
         ", " + std::to_string(p_.maxRatio) + "]");
  if (!controller_ && (p_.fixedTarget < p_.minRatio || p_.fixedTarget > p_.maxRatio))
    fail("fixed target ratio " + std::to_string(p_.fixedTarget) + " is outside the limits");
}
std::string Variator::stateName(int k) const {
  static const char* const n[] = {"primary_speed", "secondary_speed", "ratio", "loss"};
  return n[k];
}
std::string Variator::stateUnit(int k) const { return k < 2 ? "rad/s" : k == 2 ? "-" : "J"; }
double Variator::stateInertia(int k) const { return k == 0 ? p_.primaryInertia : k == 1 ? p_.secondaryInertia : 0.0; }
void Variator::initialStates(double* z0) const {
  z0[0] = 0.0;
  z0[1] = 0.0;
  z0[2] = p_.initialRatio;
  z0[3] = 0.0;
}
double Variator::ratioRate(const PowertrainContext& ctx) const {
  const double target = controller_ ? controller_->target(ctx) : p_.fixedTarget;
  return std::clamp((target - ratio(ctx)) / p_.timeConstant, -p_.maxRatioRate, p_.maxRatioRate);
}
void Variator::computeRates(const PowertrainContext& ctx, RateAccumulator& f) const { f.add(stateIndex(2), ratioRate(ctx)); }

void Variator::writeRows(const PowertrainContext& ctx, PowertrainRowWriter& w) const {
  const double i = ratio(ctx), ws = secondarySpeed(ctx);
  w.coefficient(0, stateIndex(0), 1.0, 1.0);
  w.coefficient(0, stateIndex(1), -i, -efficiencyFactor(ctx) * i);
  w.gamma(0, ratioRate(ctx) * ws);  // d/dt(w_p - i w_s) = 0 keeps the term i' w_s
  w.value(0, ctx.state(stateIndex(0)) - i * ws);
}
std::string Variator::channelName(int k) const {
  static const char* const n[] = {"belt_torque", "ratio_rate", "loss_power"};
  return n[k];
}
std::string Variator::channelUnit(int k) const {
  static const char* const u[] = {"N m", "1/s", "W"};
  return u[k];
}
double Variator::channelValue(const PowertrainContext& ctx, int k) const {
  const double lam = ctx.multiplier(rowIndex(0));
  switch (k) {
    case 0: return lam;
    case 1: return ratioRate(ctx);
    default: return lossPower(ctx);
  }
}

// ---- Final drive -------------------------------------------------------------------------

FinalDrive::FinalDrive(std::string name, std::string input, std::string inputPort, std::string wheels, double ratio,
                       double efficiency)
    : LossyTie(std::move(name), efficiency), inName_(std::move(input)), inPort_(std::move(inputPort)),
      wheelName_(std::move(wheels)), ratio_(ratio) {}

void FinalDrive::resolveReferences(const ElementDirectory& model) {
  in_ = resolveSpeedState(model, *this, inName_, inPort_);
  wheel_ = resolveSpeedState(model, *this, wheelName_, "wheels");
}
void FinalDrive::initialize() {
  if (!(ratio_ > 0)) fail("ratio must be positive, got " + std::to_string(ratio_));
  checkEfficiency();
}
void FinalDrive::writeRows(const PowertrainContext& ctx, PowertrainRowWriter& w) const {
  w.coefficient(0, in_, 1.0, 1.0);
  w.coefficient(0, wheel_, -ratio_, -efficiencyFactor(ctx) * ratio_);
  w.gamma(0, 0.0);
  w.value(0, ctx.state(in_) - ratio_ * ctx.state(wheel_));
}
double FinalDrive::channelValue(const PowertrainContext& ctx, int k) const {
  const double lam = ctx.multiplier(rowIndex(0));
  return k == 0 ? lam : efficiencyFactor(ctx) * ratio_ * lam;
}

}  // namespace odyn

// ---- Model-file kinds ------------------------------------------------------------------
namespace odyn {

namespace {

void registerClutchKinds(ElementRegistry& r) {
  const ClutchActuatorParameters ap;
  r.add({"powertrain", "clutch_actuator", "clutch pressure: engagement with engine speed, first-order lag",
         {{"engine", KeyType::Element, "", "", ""},
          {"clutch", KeyType::Element, "", "", ""},
          {"time_constant", KeyType::Number, "s", defaultText(ap.timeConstant), ""},
          {"max_pressure", KeyType::Number, "Pa", defaultText(ap.maxPressure), ""},
          {"engage_start_rpm", KeyType::Number, "rpm", defaultText(ap.engageStartRpm), "N_0: the command starts to rise"},
          {"engage_full_rpm", KeyType::Number, "rpm", defaultText(ap.engageFullRpm), "N_1: full pressure"},
          {"unlatch_rpm", KeyType::Number, "rpm", defaultText(ap.unlatchRpm),
           "the latch after lock-up lets go below this engine speed (0: never)"}},
         [](const ElementInput& in) {
           ClutchActuatorParameters p;
           p.timeConstant = in.number("time_constant");
           p.maxPressure = in.number("max_pressure");
           p.engageStartRpm = in.number("engage_start_rpm");
           p.engageFullRpm = in.number("engage_full_rpm");
           p.unlatchRpm = in.number("unlatch_rpm");
           return makeElement<ClutchActuator>(in.name(), p, in.text("engine"), in.text("clutch"));
         }});
  const WetClutchParameters cp;
  r.add({"powertrain", "wet_clutch", "wet multi-plate clutch: slipping or locked (an event switches)",
         {{"input", KeyType::Element, "", "", "input shaft or speed source"},
          {"output", KeyType::Element, "", "", "output shaft or speed source"},
          {"input_port", KeyType::Text, "", "none", "which speed of a multi-speed input (e.g. a variator's primary)"},
          {"output_port", KeyType::Text, "", "none", ""},
          {"mu", KeyType::Number, "", defaultText(cp.friction), "friction coefficient"},
          {"faces", KeyType::Integer, "", std::to_string(cp.faces), "friction interfaces"},
          {"outer_radius", KeyType::Number, "m", defaultText(cp.outerRadius), ""},
          {"inner_radius", KeyType::Number, "m", defaultText(cp.innerRadius), ""},
          {"actuator", KeyType::Element, "", "none", "the clutch actuator giving the pressure"},
          {"pressure", KeyType::Number, "Pa", "0", "a fixed pressure, without an actuator"}},
         [](const ElementInput& in) {
           WetClutchParameters p;
           p.friction = in.number("mu");
           p.faces = in.integer("faces");
           p.outerRadius = in.number("outer_radius");
           p.innerRadius = in.number("inner_radius");
           p.actuator = in.text("actuator");
           p.fixedPressure = in.number("pressure");
           return makeElement<WetClutch>(in.name(), p, in.text("input"), in.text("output"), in.text("input_port"), in.text("output_port"));
         }});
}

void registerCvtKinds(ElementRegistry& r) {
  const RatioControllerParameters rp = defaultRatioController();
  r.add({"powertrain", "ratio_controller", "CVT ratio schedule from pedal and secondary speed",
         {{"driver", KeyType::Element, "", "", ""},
          {"clutch", KeyType::Element, "", "", ""},
          {"variator", KeyType::Element, "", "", ""},
          {"min_ratio", KeyType::Number, "", defaultText(rp.minRatio), ""},
          {"max_ratio", KeyType::Number, "", defaultText(rp.maxRatio), ""}},
         [](const ElementInput& in) {
           RatioControllerParameters p = defaultRatioController();
           p.minRatio = in.number("min_ratio");
           p.maxRatio = in.number("max_ratio");
           return makeElement<RatioController>(in.name(), p, in.text("driver"), in.text("clutch"), in.text("variator"));
         }});
  const VariatorParameters vp;
  r.add({"powertrain", "cvt_variator", "CVT variator: primary and secondary inertias, ratio state with a lag",
         {{"controller", KeyType::Element, "", "none", "the ratio controller (none: target_ratio)"},
          {"primary_inertia", KeyType::Number, "kg m^2", defaultText(vp.primaryInertia), ""},
          {"secondary_inertia", KeyType::Number, "kg m^2", defaultText(vp.secondaryInertia), ""},
          {"time_constant", KeyType::Number, "s", defaultText(vp.timeConstant), ""},
          {"efficiency", KeyType::Number, "", defaultText(vp.efficiency), ""},
          {"min_ratio", KeyType::Number, "", defaultText(vp.minRatio), ""},
          {"max_ratio", KeyType::Number, "", defaultText(vp.maxRatio), ""},
          {"initial_ratio", KeyType::Number, "", defaultText(vp.initialRatio), ""},
          {"target_ratio", KeyType::Number, "", defaultText(vp.fixedTarget), "without a controller"}},
         [](const ElementInput& in) {
           VariatorParameters p;
           p.controller = in.text("controller");
           p.primaryInertia = in.number("primary_inertia");
           p.secondaryInertia = in.number("secondary_inertia");
           p.timeConstant = in.number("time_constant");
           p.efficiency = in.number("efficiency");
           p.minRatio = in.number("min_ratio");
           p.maxRatio = in.number("max_ratio");
           p.initialRatio = in.number("initial_ratio");
           p.fixedTarget = in.number("target_ratio");
           return makeElement<Variator>(in.name(), p);
         }});
  r.add({"powertrain", "final_drive", "fixed final-drive ratio to a lumped vehicle's wheels",
         {{"input", KeyType::Element, "", "", ""},
          {"input_port", KeyType::Text, "", "none", ""},
          {"wheels", KeyType::Element, "", "", "the lumped vehicle"},
          {"ratio", KeyType::Number, "", defaultText(FinalDrive::kDefaultRatio), ""},
          {"efficiency", KeyType::Number, "", defaultText(FinalDrive::kDefaultEfficiency), ""}},
         [](const ElementInput& in) {
           return makeElement<FinalDrive>(in.name(), in.text("input"), in.text("input_port"), in.text("wheels"), in.number("ratio"),
                             in.number("efficiency"));
         }});
}

}  // namespace

void registerClutchAndCvtKinds(ElementRegistry& r) {
  registerClutchKinds(r);
  registerCvtKinds(r);
}

}  // namespace odyn
