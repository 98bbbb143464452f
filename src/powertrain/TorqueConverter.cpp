#include "odyn/powertrain/TorqueConverter.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "odyn/powertrain/Driveline.h"
#include "odyn/elements/ElementRegistry.h"
#include "odyn/elements/ElementDirectory.h"
#include "odyn/multibody/Body.h"
#include "odyn/multibody/Force.h"

namespace odyn {

TorqueConverterParameters defaultTorqueConverter() {
  TorqueConverterParameters p;
  const std::vector<double> sr{0.0, 0.2, 0.4, 0.6, 0.8, 0.87, 0.95};
  p.capacityFactor = LinearTable(sr, {135.0, 136.0, 138.0, 142.0, 160.0, 185.0, 260.0});
  p.torqueRatio = LinearTable(sr, {2.1, 1.85, 1.6, 1.35, 1.1, 1.0, 1.0});
  return p;
}

TorqueConverter::TorqueConverter(std::string name, TorqueConverterParameters p, std::string input, std::string output,
                                 std::string inputPort, std::string outputPort)
    : FrictionCoupling(std::move(name)), p_(std::move(p)), inName_(std::move(input)), outName_(std::move(output)),
      inPort_(std::move(inputPort)), outPort_(std::move(outputPort)) {}

void TorqueConverter::resolveReferences(const ElementDirectory& model) {
  in_ = resolveSpeedState(model, *this, inName_, inPort_);
  out_ = resolveSpeedState(model, *this, outName_, outPort_);
}

void TorqueConverter::initialize() {
  if (in_ == out_) fail("input and output are the same shaft");
  for (const LinearTable* t : {&p_.capacityFactor, &p_.torqueRatio}) {
    const char* what = t == &p_.capacityFactor ? "capacity-factor" : "torque-ratio";
    if (t->x().size() < 2) fail(std::string("the ") + what + " table needs at least 2 points");
    if (t->x().front() != 0.0 || !(t->x().back() < 1.0))
      fail(std::string("the ") + what + " table must start at speed ratio 0 and end below 1 (the torque falls to zero at 1)");
    for (double y : t->y())
      if (!(y > 0) || !std::isfinite(y)) fail(std::string("the ") + what + " table's values must be positive and finite");
  }
  if (p_.capacityFactor.x().back() != p_.torqueRatio.x().back())
    fail("the capacity-factor and torque-ratio tables must end at the same speed ratio");
}

double TorqueConverter::fluidTorque(double w, double sr) const {
  const double src = p_.capacityFactor.x().back();  // the coupling region ends the tables
  const double n = std::abs(w) * 30.0 / std::numbers::pi;
  const double k = p_.capacityFactor(std::min(sr, src));
  const double fade = sr <= src ? 1.0 : (1.0 - sr) / (1.0 - src);
  return std::copysign((n / k) * (n / k) * fade, w);
}

TorqueConverter::Torques TorqueConverter::hydrodynamic(double wp, double wt) const {
  Torques t;
  if (std::abs(wp) >= std::abs(wt)) {  // the pump drives (SR <= 1)
    if (wp == 0.0) return t;
    const double sr = std::clamp(wt / wp, 0.0, 1.0);
    const double tp = fluidTorque(wp, sr);
    t.input = -tp;
    t.output = p_.torqueRatio(std::min(sr, p_.torqueRatio.x().back())) * tp;
  } else {  // coasting: the turbine drives, as a coupling
    const double sr = std::clamp(wp / wt, 0.0, 1.0);
    const double tt = fluidTorque(wt, sr);
    t.output = -tt;
    t.input = tt;
  }
  return t;
}

double TorqueConverter::lockupCapacity(const PowertrainContext& ctx) const {
  return p_.lockup ? std::max(p_.lockup->value(ctx.t), 0.0) : 0.0;
}

double TorqueConverter::lockupTorque(const PowertrainContext& ctx) const {
  const int m = ctx.mode(modeOffset());
  if (m == kLocked) return ctx.multiplier(rowIndex(0));
  return m == kSlipForward ? lockupCapacity(ctx) : -lockupCapacity(ctx);
}

double TorqueConverter::speedRatio(const PowertrainContext& ctx) const {
  const double wp = ctx.state(in_), wt = ctx.state(out_);
  return wp != 0.0 ? wt / wp : 0.0;
}

void TorqueConverter::computeRates(const PowertrainContext& ctx, RateAccumulator& f) const {
  const Torques h = hydrodynamic(ctx.state(in_), ctx.state(out_));
  f.add(in_, h.input);
  f.add(out_, h.output);
  if (locked(ctx)) return;  // the row carries the lock-up torque
  const double c = lockupTorque(ctx);
  f.add(in_, -c);
  f.add(out_, c);
}

// Power the element takes from its shafts and does not return: fluid and clutch slip.
double TorqueConverter::quadratureRate(const PowertrainContext& ctx, int) const {
  const double wp = ctx.state(in_), wt = ctx.state(out_);
  const Torques h = hydrodynamic(wp, wt);
  const double fluid = -(h.input * wp + h.output * wt);
  return locked(ctx) ? fluid : fluid + lockupTorque(ctx) * (wp - wt);
}

std::string TorqueConverter::channelName(int k) const {
  static const char* const n[] = {"speed_ratio", "pump_torque", "turbine_torque", "lockup_torque", "locked"};
  return n[k];
}
std::string TorqueConverter::channelUnit(int k) const {
  static const char* const u[] = {"-", "N m", "N m", "N m", "-"};
  return u[k];
}
double TorqueConverter::channelValue(const PowertrainContext& ctx, int k) const {
  const Torques h = hydrodynamic(ctx.state(in_), ctx.state(out_));
  switch (k) {
    case 0: return speedRatio(ctx);
    case 1: return -h.input;
    case 2: return h.output;
    case 3: return lockupTorque(ctx);
    default: return locked(ctx) ? 1.0 : 0.0;
  }
}

// ---- Model-file kind -------------------------------------------------------------------

void registerTorqueConverterKinds(ElementRegistry& r) {
  r.add({"powertrain", "torque_converter",
         "hydrodynamic torque converter (capacity factor and torque ratio against speed ratio) with a lock-up clutch",
         {{"input", KeyType::Element, "", "", "pump (impeller) shaft or speed source"},
          {"output", KeyType::Element, "", "", "turbine shaft or speed source"},
          {"input_port", KeyType::Text, "", "none", ""},
          {"output_port", KeyType::Text, "", "none", ""},
          {"capacity_factor", KeyType::Table, "-, rpm/sqrt(N m)", "none",
           "K against speed ratio, from SR 0 to the coupling region's end (< 1); default: illustrative data",
           {"speed_ratio", "value"}},
          {"torque_ratio", KeyType::Table, "-, -", "none", "TR against speed ratio, the same speed ratios; default: illustrative data",
           {"speed_ratio", "value"}},
          {"lockup", KeyType::Function, "N m", "none", "lock-up clutch capacity against time (none: no lock-up clutch)"}},
         [](const ElementInput& in) {
           TorqueConverterParameters p = defaultTorqueConverter();
           auto table = [&](const char* key, LinearTable& out) {
             if (!in.has(key)) return;
             try {
               out = LinearTable(in.numberList(key, "speed_ratio"), in.numberList(key, "value"));
             } catch (const std::invalid_argument& e) {
               in.fail(key, in.who() + ": " + key + ": " + e.what());
             }
           };
           table("capacity_factor", p.capacityFactor);
           table("torque_ratio", p.torqueRatio);
           if (in.has("lockup")) p.lockup = in.function("lockup");
           return makeElement<TorqueConverter>(in.name(), p, in.text("input"), in.text("output"), in.text("input_port"),
                                  in.text("output_port"));
         }});
}

}  // namespace odyn
