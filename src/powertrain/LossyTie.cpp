#include "odyn/powertrain/LossyTie.h"

namespace odyn {

double LossyTie::efficiencyFactor(const PowertrainContext& ctx) const {
  return ctx.mode(modeOffset()) == 0 ? eta_ : 1.0 / eta_;
}

double LossyTie::lossPower(const PowertrainContext& ctx) const {
  return ctx.multiplier(rowIndex(0)) * ctx.state(inputState()) * (1 - efficiencyFactor(ctx));
}

double LossyTie::switchingFunction(const PowertrainContext& ctx, int) const {
  const double P = ctx.multiplier(rowIndex(0)) * ctx.state(inputState());
  return (ctx.mode(modeOffset()) == 0 ? P : -P) + kPowerHysteresis;
}

std::string LossyTie::handleEvent(const PowertrainContext& ctx, int, std::vector<int>& modes) const {
  modes[static_cast<std::size_t>(modeOffset())] = 1 - ctx.mode(modeOffset());
  return "power flow reversed";
}

void LossyTie::checkEfficiency() const {
  if (!(eta_ > 0 && eta_ <= 1)) fail("efficiency must be in (0, 1], got " + std::to_string(eta_));
}

}  // namespace odyn
