#include "odyn/powertrain/FrictionCoupling.h"

#include <cmath>

namespace odyn {

void FrictionCoupling::writeRows(const PowertrainContext& ctx, PowertrainRowWriter& w) const {
  w.coefficient(0, in_, 1.0, 1.0);
  w.coefficient(0, out_, -1.0, -1.0);
  w.gamma(0, 0.0);
  w.value(0, slip(ctx));
}

double FrictionCoupling::switchingFunction(const PowertrainContext& ctx, int k) const {
  const int m = ctx.mode(modeOffset());
  if (k == 0) {  // lock-up: the slip speed reaching zero
    if (m == kLocked || !canLock(ctx)) return 1.0;
    return m == kSlipForward ? slip(ctx) : -slip(ctx);
  }
  // break-away: the torque the lock needs exceeding the capacity
  if (m != kLocked) return 1.0;
  return lockCapacity(ctx) - std::abs(ctx.multiplier(rowIndex(0)));
}

std::string FrictionCoupling::handleEvent(const PowertrainContext& ctx, int k, std::vector<int>& modes) const {
  int& m = modes[static_cast<std::size_t>(modeOffset())];
  if (k == 0) {
    m = kLocked;
    onLock(modes);
    return "lock-up";
  }
  m = ctx.multiplier(rowIndex(0)) >= 0 ? kSlipForward : kSlipBackward;
  return "break-away";
}

void FrictionCoupling::validateModes(const PowertrainContext& ctx, std::vector<int>& modes) const {
  int& m = modes[static_cast<std::size_t>(modeOffset())];
  if (m != kLocked) return;
  const double lam = ctx.multiplier(rowIndex(0));
  if (std::abs(lam) > lockCapacity(ctx)) m = lam >= 0 ? kSlipForward : kSlipBackward;
}

}  // namespace odyn
