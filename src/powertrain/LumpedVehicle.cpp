#include "odyn/powertrain/LumpedVehicle.h"

#include <cmath>

#include "odyn/powertrain/Driver.h"
#include "odyn/elements/ElementRegistry.h"
#include "odyn/elements/ElementDirectory.h"
#include "odyn/multibody/Body.h"
#include "odyn/multibody/Force.h"

namespace odyn {

LumpedVehicle::LumpedVehicle(std::string name, const LumpedVehicleParameters& p, std::string driver)
    : PowertrainElement(std::move(name)), p_(p), driverName_(std::move(driver)) {}

void LumpedVehicle::resolveReferences(const ElementDirectory& model) {
  if (!driverName_.empty()) driver_ = &require<DriverCommand>(model, driverName_, "driver");
}

void LumpedVehicle::initialize() {
  auto positive = [&](double v, const char* what) {
    if (!(v > 0) || !std::isfinite(v)) fail(std::string(what) + " must be positive, got " + std::to_string(v));
  };
  positive(p_.mass, "mass");
  positive(p_.tireRadius, "tire radius");
  positive(p_.wheelInertia, "wheel inertia");
  positive(p_.wheelbase, "wheelbase");
  if (!(p_.cgToRearAxle > 0 && p_.cgToRearAxle < p_.wheelbase)) fail("the CoM must lie between the axles");
  if (p_.dragCoefficient < 0 || p_.rollingResistance < 0 || p_.frontalArea < 0) fail("road-load coefficients must be >= 0");
  if (!(p_.D > 0)) fail("tire friction D must be positive");
}

std::string LumpedVehicle::stateName(int k) const {
  static const char* const n[] = {"speed", "distance", "wheel_speed", "drag_energy", "rolling_energy",
                                  "slip_energy", "brake_energy", "grade_energy"};
  return n[k];
}
std::string LumpedVehicle::stateUnit(int k) const {
  static const char* const u[] = {"m/s", "m", "rad/s", "J", "J", "J", "J", "J"};
  return u[k];
}
double LumpedVehicle::quadratureRate(const PowertrainContext& ctx, int k) const {
  const Forces F = forces(ctx);
  const double v = ctx.state(stateIndex(0)), w = ctx.state(stateIndex(2));
  switch (k) {
    case 3: return F.drag * v;
    case 4: return F.rolling * v;
    case 5: return p_.rigidTire ? 0.0 : F.Fx * (w * p_.tireRadius - v);
    case 6: return F.brake * w;
    default: return F.grade * v;
  }
}
double LumpedVehicle::stateInertia(int k) const {
  const double r = p_.tireRadius;
  if (k == 0) return p_.mass + 2 * p_.wheelInertia / (r * r);  // undriven wheels roll
  if (k == 2) return 2 * p_.wheelInertia;                      // the two driven wheels
  return 0.0;
}
void LumpedVehicle::initialStates(double* z0) const {
  z0[0] = p_.initialSpeed;
  z0[1] = 0.0;
  z0[2] = p_.initialSpeed / p_.tireRadius;
  for (int k = 3; k < 8; ++k) z0[k] = 0.0;
}

LumpedVehicle::Forces LumpedVehicle::forces(const PowertrainContext& ctx) const {
  Forces F{};
  const double v = ctx.state(stateIndex(0)), w = ctx.state(stateIndex(2)), r = p_.tireRadius;
  const double m = p_.mass, g = p_.gravity;
  F.drag = 0.5 * p_.airDensity * p_.dragCoefficient * p_.frontalArea * v * std::abs(v);
  // Rolling resistance, smoothed through standstill so the car does not creep backwards.
  F.rolling = p_.rollingResistance * m * g * std::cos(p_.grade) * std::tanh(v / 0.05);
  F.grade = m * g * std::sin(p_.grade);
  const double brake = driver_ ? driver_->brake(ctx) : 0.0;
  F.brake = brake * p_.maxBrakeTorque * std::tanh(w / 0.5);
  if (p_.rigidTire) return F;
  // Slip well defined at standstill: the denominator never falls below 1 m/s.
  F.slip = (w * r - v) / std::max({std::abs(v), std::abs(w * r), 1.0});
  const double Bk = p_.B * F.slip;
  const double mu = p_.D * std::sin(p_.C * std::atan(Bk - p_.E * (Bk - std::atan(Bk))));
  // Front load with longitudinal transfer; a_x = (Fx - resistances)/m_v, Fx = mu Fzf, solved
  // in closed form for Fzf.
  const double L = p_.wheelbase, b = p_.cgToRearAxle, h = p_.cgHeight, mv = stateInertia(0);
  const double R = F.drag + F.rolling + F.grade;
  F.Fz = (m * g * b / L + m * h * R / (L * mv)) / (1 + m * h * mu / (L * mv));
  F.Fx = mu * F.Fz;
  return F;
}

void LumpedVehicle::computeRates(const PowertrainContext& ctx, RateAccumulator& f) const {
  const Forces F = forces(ctx);
  f.add(stateIndex(0), F.Fx - F.drag - F.rolling - F.grade);
  f.add(stateIndex(1), ctx.state(stateIndex(0)));
  f.add(stateIndex(2), -F.Fx * p_.tireRadius - F.brake);
}

void LumpedVehicle::writeRows(const PowertrainContext& ctx, PowertrainRowWriter& w) const {
  // Rigid tire: v - r w = 0; the multiplier is minus the tire force.
  w.coefficient(0, stateIndex(0), 1.0, 1.0);
  w.coefficient(0, stateIndex(2), -p_.tireRadius, -p_.tireRadius);
  w.gamma(0, 0.0);
  w.value(0, ctx.state(stateIndex(0)) - p_.tireRadius * ctx.state(stateIndex(2)));
}

std::string LumpedVehicle::channelName(int k) const {
  // The distance is a state, written as such: no channel repeats it (it was written twice).
  static const char* const n[] = {"speed_kmh", "acceleration", "slip", "tire_force", "front_load", "drag"};
  return n[k];
}
std::string LumpedVehicle::channelUnit(int k) const {
  static const char* const u[] = {"km/h", "m/s^2", "-", "N", "N", "N"};
  return u[k];
}
double LumpedVehicle::channelValue(const PowertrainContext& ctx, int k) const {
  const Forces F = forces(ctx);
  switch (k) {
    case 0: return 3.6 * ctx.state(stateIndex(0));
    case 1: return ctx.rate(stateIndex(0));
    case 2: return F.slip;
    case 3: return p_.rigidTire ? -ctx.multiplier(rowIndex(0)) : F.Fx;
    case 4: return F.Fz;
    default: return F.drag;
  }
}

}  // namespace odyn

// ---- Model-file kinds ------------------------------------------------------------------
namespace odyn {

void registerLumpedVehicleKinds(ElementRegistry& r) {
  const LumpedVehicleParameters d;
  r.add({"powertrain", "lumped_vehicle", "longitudinal vehicle of the paper: mass, drag, rolling resistance, wheel slip",
         {{"driver", KeyType::Element, "", "none", ""},
          {"mass", KeyType::Number, "kg", defaultText(d.mass), ""},
          {"drag_coefficient", KeyType::Number, "", defaultText(d.dragCoefficient), ""},
          {"frontal_area", KeyType::Number, "m^2", defaultText(d.frontalArea), ""},
          {"rolling_resistance", KeyType::Number, "", defaultText(d.rollingResistance), ""},
          {"grade", KeyType::Number, "rad", defaultText(d.grade), "positive uphill"},
          {"tire_radius", KeyType::Number, "m", defaultText(d.tireRadius), ""},
          {"wheel_inertia", KeyType::Number, "kg m^2", defaultText(d.wheelInertia), "per wheel"},
          {"road_mu", KeyType::Number, "", defaultText(d.D), "peak friction D of the slip curve"},
          {"rigid_tire", KeyType::Boolean, "", "false", "no slip: the wheels roll"},
          {"initial_speed", KeyType::Number, "m/s", "0", ""}},
         [](const ElementInput& in) {
           LumpedVehicleParameters p;
           p.mass = in.number("mass");
           p.dragCoefficient = in.number("drag_coefficient");
           p.frontalArea = in.number("frontal_area");
           p.rollingResistance = in.number("rolling_resistance");
           p.grade = in.number("grade");
           p.tireRadius = in.number("tire_radius");
           p.wheelInertia = in.number("wheel_inertia");
           p.D = in.number("road_mu");
           p.rigidTire = in.boolean("rigid_tire");
           p.initialSpeed = in.number("initial_speed");
           return makeElement<LumpedVehicle>(in.name(), p, in.text("driver"));
         }});
}

}  // namespace odyn
