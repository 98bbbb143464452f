// Driver, throttle actuator and engine (powertrain.md B1-B3).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "odyn/powertrain/Driver.h"
#include "odyn/powertrain/Engine.h"
#include "odyn/powertrain/LumpedVehicle.h"
#include "odyn/elements/ElementRegistry.h"
#include "odyn/elements/ElementDirectory.h"
#include "odyn/multibody/Body.h"
#include "odyn/multibody/Force.h"

namespace odyn {

namespace {
constexpr double kRadPerSecPerRpm = 2 * std::numbers::pi / 60;
double sat01(double x) { return std::clamp(x, 0.0, 1.0); }
}  // namespace

// ---- Driver ------------------------------------------------------------------------------

Driver::Driver(std::string name, DriverParameters p) : PowertrainElement(std::move(name)), p_(std::move(p)) {}

void Driver::resolveReferences(const ElementDirectory& model) {
  if (!followsSpeed()) return;
  if (p_.vehicle.find('.') != std::string::npos) {
    MarkerRef ref;
    try {
      ref = MarkerRef::parse(p_.vehicle);
    } catch (const std::invalid_argument& e) {
      fail(e.what());  // a ModelError naming the driver, not a bare std:: exception
    }
    marker_ = &model.resolveMarker(ref, *this);
  } else {
    vehicle_ = &require<VehicleSpeedSignal>(model, p_.vehicle, "vehicle");
  }
}

std::vector<const Body*> Driver::bodiesRead() const {
  if (marker_) return {marker_->body};
  return {};
}

double Driver::vehicleSpeed(const PowertrainContext& ctx) const {
  if (vehicle_) return vehicle_->forwardSpeed(ctx);
  if (!ctx.bodies) return 0.0;
  const BodyKinematics& b = ctx.bodies->of(*marker_->body);
  const Vec3 fx = b.A * marker_->axisF();
  Vec3 hx(fx.x(), fx.y(), 0.0);
  hx = hx.norm() > 0 ? Vec3(hx.normalized()) : Vec3::UnitX();
  return b.pointVelocity(marker_->point).dot(hx);
}

void Driver::initialize() {
  if (followsSpeed() && !p_.speedTarget) fail("speed following needs a speed target (or give a pedal script)");
  if (p_.kp < 0 || p_.ki < 0) fail("controller gains must be >= 0");
}

double Driver::rawPi(const PowertrainContext& ctx) const {
  const double e = p_.speedTarget->value(ctx.t) - vehicleSpeed(ctx);
  return p_.kp * e + p_.ki * ctx.state(stateIndex(0));
}

double Driver::pedal(const PowertrainContext& ctx) const {
  if (!followsSpeed()) return sat01(p_.pedal->value(ctx.t));
  return sat01(rawPi(ctx));
}

std::string Driver::channelName(int k) const {
  static const char* const n[] = {"pedal", "brake", "target_speed", "followed_speed"};
  return n[k];
}

double Driver::channelValue(const PowertrainContext& ctx, int k) const {
  switch (k) {
    case 0: return pedal(ctx);
    case 1: return brake(ctx);
    case 2: return p_.speedTarget->value(ctx.t);
    default: return vehicleSpeed(ctx);
  }
}

double Driver::brake(const PowertrainContext& ctx) const { return p_.brake ? sat01(p_.brake->value(ctx.t)) : 0.0; }

void Driver::computeRates(const PowertrainContext& ctx, RateAccumulator& f) const {
  if (!followsSpeed()) return;
  const double e = p_.speedTarget->value(ctx.t) - vehicleSpeed(ctx);
  const double u = rawPi(ctx);
  // Anti-windup by back-calculation (Astrom & Hagglund, Advanced PID Control, 2006, sec.
  // 3.5): the integral is pulled back by the excess of u over the pedal's range with the
  // tracking time Tt = Ti / 4 = kp / (4 ki). Unlike conditional integration (a rate
  // switching between e and 0) the rate stays continuous, so a controller resting on its
  // limit does not chatter and the step size does not collapse there (issue 10: IDA took
  // 4e-8 s steps on the speed-following car at the pedal's limit).
  const double excess = u - sat01(u);
  // 1 / (ki Tt); without a proportional gain, Tt = 1 s.
  const double pull = p_.kp > 0 ? 4.0 / p_.kp : (p_.ki > 0 ? 1.0 / p_.ki : 0.0);
  f.add(stateIndex(0), e - pull * excess);
}

// ---- Throttle ----------------------------------------------------------------------------

ThrottleActuator::ThrottleActuator(std::string name, ThrottleParameters p, std::string driver, std::string engine)
    : PowertrainElement(std::move(name)), p_(p), driverName_(std::move(driver)), engineName_(std::move(engine)) {}

void ThrottleActuator::resolveReferences(const ElementDirectory& model) {
  driver_ = &require<DriverCommand>(model, driverName_, "driver");
  engineSpeed_ = resolveSpeedState(model, *this, engineName_, "", "engine");
}
void ThrottleActuator::initialize() {
  if (!(p_.timeConstant > 0)) fail("time constant must be positive, got " + std::to_string(p_.timeConstant) + " s");
}
void ThrottleActuator::computeRates(const PowertrainContext& ctx, RateAccumulator& f) const {
  f.add(stateIndex(0), (driver_->pedal(ctx) - ctx.state(stateIndex(0))) / p_.timeConstant);
}
double ThrottleActuator::opening(const PowertrainContext& ctx) const {
  const double governor = std::clamp(p_.idleBase + p_.idleGainPerRpm * (p_.idleSpeedRpm - ctx.state(engineSpeed_) / kRadPerSecPerRpm), 0.0,
                                     p_.idleMaxOpening);
  return std::max(ctx.state(stateIndex(0)), governor);
}

// ---- Engine ------------------------------------------------------------------------------

Table2D defaultTorqueMap() {
  const std::vector<double> N = {750, 1000, 1500, 2000, 2500, 3000, 3500, 4000, 4500, 5000, 5500, 6000, 6500, 7000};
  const std::vector<double> wot = {125, 132, 148, 160, 168, 175, 180, 184, 185, 182, 175, 160, 140, 0};
  const std::vector<double> th = {0, 0.01, 0.02, 0.035, 0.05, 0.075, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4,
                                  0.45, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
  std::vector<std::vector<double>> z(th.size(), std::vector<double>(N.size()));
  for (std::size_t i = 0; i < th.size(); ++i)
    for (std::size_t j = 0; j < N.size(); ++j) {
      const double n = N[j] / 1000, fr = -(10 + 2.5 * n + 0.25 * n * n);
      const double ths = 0.25 + 0.55 * N[j] / 6500;
      const double r = 1 - std::min(th[i] / ths, 1.0);
      z[i][j] = fr + (wot[j] - fr) * (1 - r * r);
    }
  return Table2D(th, N, z);
}

Table2D defaultBsfcMap() {
  return Table2D({1000, 2000, 3000, 4000, 5000, 6000}, {1, 2, 3, 4, 6, 8, 10},
                 {{612, 403, 337, 308, 286, 284, 288},
                  {594, 396, 335, 301, 259, 245, 263},
                  {522, 365, 311, 279, 256, 245, 259},
                  {522, 356, 318, 304, 275, 254, 266},
                  {684, 461, 378, 333, 284, 279, 284},
                  {756, 529, 432, 374, 313, 295, 288}});
}

Engine::Engine(std::string name, EngineParameters p, std::string throttle)
    : PowertrainElement(std::move(name)), p_(std::move(p)), throttleName_(std::move(throttle)) {
  if (p_.torqueMap.x().empty()) p_.torqueMap = defaultTorqueMap();
  if (p_.bsfcMap.x().empty()) p_.bsfcMap = defaultBsfcMap();
}

void Engine::resolveReferences(const ElementDirectory& model) {
  throttle_ = &require<ThrottleSignal>(model, throttleName_, "throttle");
}
void Engine::initialize() {
  if (!(p_.inertia > 0)) fail("inertia must be positive, got " + std::to_string(p_.inertia) + " kg m^2");
  if (!(p_.torqueTimeConstant > 0)) fail("torque time constant must be positive");
  if (!(p_.displacement > 0)) fail("displacement must be positive");
  if (!(p_.fuelDensity > 0)) fail("fuel density must be positive");
}
std::string Engine::stateName(int k) const {
  static const char* const n[] = {"speed", "torque", "fuel_mass", "work"};
  return n[k];
}
std::string Engine::stateUnit(int k) const {
  static const char* const u[] = {"rad/s", "N m", "g", "J"};
  return u[k];
}
void Engine::initialStates(double* z0) const {
  z0[0] = p_.initialSpeedRpm * kRadPerSecPerRpm;
  z0[1] = 0.0;
  z0[2] = 0.0;
  z0[3] = 0.0;
}
double Engine::speedRpm(const PowertrainContext& ctx) const { return speed(ctx) / kRadPerSecPerRpm; }

double Engine::fuelRate(const PowertrainContext& ctx) const {
  const double N = speedRpm(ctx), Te = torque(ctx), theta = throttle_->opening(ctx);
  if (theta < 1e-6 && N > p_.fuelCutSpeedRpm) return 0.0;  // overrun fuel cut
  const double bmepBar = 4 * std::numbers::pi * Te / p_.displacement / 1e5;
  const double power = std::max(Te * speed(ctx), 0.0);
  const double rate = p_.bsfcMap(N, bmepBar) * power / 3.6e6;
  return std::max(rate, p_.idleFuelRate * N / 750.0);
}

void Engine::computeRates(const PowertrainContext& ctx, RateAccumulator& f) const {
  const double target = p_.torqueMap(throttle_->opening(ctx), speedRpm(ctx));
  f.add(stateIndex(0), torque(ctx));
  f.add(stateIndex(1), (target - torque(ctx)) / p_.torqueTimeConstant);
  f.add(stateIndex(2), fuelRate(ctx));
}

std::string Engine::channelName(int k) const {
  static const char* const n[] = {"speed_rpm", "fuel_volume", "fuel_rate"};
  return n[k];
}
std::string Engine::channelUnit(int k) const {
  static const char* const u[] = {"rpm", "L", "g/s"};
  return u[k];
}
double Engine::channelValue(const PowertrainContext& ctx, int k) const {
  switch (k) {
    case 0: return speedRpm(ctx);
    case 1: return ctx.state(stateIndex(2)) / p_.fuelDensity;
    default: return fuelRate(ctx);
  }
}

}  // namespace odyn

// ---- Model-file kinds ------------------------------------------------------------------
namespace odyn {

void registerDriverAndEngineKinds(ElementRegistry& r) {
  const DriverParameters dp;
  r.add({"powertrain", "driver", "scripted pedals, or a PI speed-following driver",
         {{"pedal", KeyType::Function, "", "none", "accelerator 0..1 against time (none: follow speed_target)"},
          {"brake", KeyType::Function, "", "none", "brake 0..1 against time"},
          {"speed_target", KeyType::Function, "m/s", "none", "speed to follow against time"},
          {"kp", KeyType::Number, "s/m", defaultText(dp.kp), "proportional gain"},
          {"ki", KeyType::Number, "1/m", defaultText(dp.ki), "integral gain"},
          {"vehicle", KeyType::ElementOrMarker, "", "none", "the lumped vehicle, or a chassis marker, whose speed is followed"}},
         [](const ElementInput& in) {
           DriverParameters p;
           if (in.has("pedal")) p.pedal = in.function("pedal");
           if (in.has("brake")) p.brake = in.function("brake");
           if (in.has("speed_target")) p.speedTarget = in.function("speed_target");
           p.kp = in.number("kp");
           p.ki = in.number("ki");
           p.vehicle = in.text("vehicle");
           return makeElement<Driver>(in.name(), p);
         }});
  const ThrottleParameters tp;
  r.add({"powertrain", "throttle", "throttle actuator: first-order lag of the pedal, idle control",
         {{"driver", KeyType::Element, "", "", ""},
          {"engine", KeyType::Element, "", "", ""},
          {"time_constant", KeyType::Number, "s", defaultText(tp.timeConstant), ""},
          {"idle_speed_rpm", KeyType::Number, "rpm", defaultText(tp.idleSpeedRpm), ""}},
         [](const ElementInput& in) {
           ThrottleParameters p;
           p.timeConstant = in.number("time_constant");
           p.idleSpeedRpm = in.number("idle_speed_rpm");
           return makeElement<ThrottleActuator>(in.name(), p, in.text("driver"), in.text("engine"));
         }});
  const EngineParameters ep;
  r.add({"powertrain", "engine", "engine: torque map of throttle and speed with a first-order torque lag",
         {{"throttle", KeyType::Element, "", "", ""},
          {"inertia", KeyType::Number, "kg m^2", defaultText(ep.inertia), ""},
          {"torque_time_constant", KeyType::Number, "s", defaultText(ep.torqueTimeConstant), ""},
          {"displacement", KeyType::Number, "m^3", defaultText(ep.displacement), ""},
          {"initial_speed_rpm", KeyType::Number, "rpm", defaultText(ep.initialSpeedRpm), ""},
          {"torque_map", KeyType::Table, "-, rpm, N m", "none", "torque rows (one per throttle) against speed",
           {"throttle", "speed_rpm", "torque"}}},
         [](const ElementInput& in) {
           EngineParameters p;
           p.inertia = in.number("inertia");
           p.torqueTimeConstant = in.number("torque_time_constant");
           p.displacement = in.number("displacement");
           p.initialSpeedRpm = in.number("initial_speed_rpm");
           if (in.has("torque_map")) p.torqueMap = in.table2D("torque_map", "throttle", "speed_rpm", "torque");
           return makeElement<Engine>(in.name(), p, in.text("throttle"));
         }});
}

}  // namespace odyn
