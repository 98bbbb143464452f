#pragma once
// RollingContact: a capability of force elements that roll on the ground (a tire). A rolling
// start asks each such element for the wheel spin that makes it roll without slip; forces
// that do not roll do not implement it, so the force base knows no tire concept.
#include <optional>
#include <utility>

#include "odyn/core/Types.h"

namespace odyn {

class Body;
class KinematicsView;

class RollingContact {
 public:
  virtual ~RollingContact() = default;
  /// The body and the angular velocity (global) that make the element roll without slip
  /// when the vehicle translates at `velocity`; none when it is off the ground.
  virtual std::optional<std::pair<const Body*, Vec3>> rollingSpin(const KinematicsView& kin, const Vec3& velocity) const = 0;
};

}  // namespace odyn
