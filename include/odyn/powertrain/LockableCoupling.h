#pragma once
// LockableCoupling: a capability of powertrain elements that join two speeds and can lock
// them together (a wet clutch, a torque converter's lock-up clutch). Elements that only ask
// whether the coupling is locked (the CVT ratio controller) depend on this, not on a kind.
namespace odyn {

struct PowertrainContext;

class LockableCoupling {
 public:
  virtual ~LockableCoupling() = default;
  virtual bool locked(const PowertrainContext& ctx) const = 0;
};

}  // namespace odyn
