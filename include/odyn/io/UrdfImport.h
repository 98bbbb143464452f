#pragma once
// URDF mechanisms (through urdfdom) into a Model. The public header does not include
// urdfdom. Links become bodies (body frame at the link's centre of mass, inertia from its
// inertial), joints become revolute (revolute, continuous), translational (prismatic),
// fixed, or nothing (floating: a free body); planar joints are rejected. Joint limits and
// mimic joints are not modelled: they are rejected unless the caller sets ignoreLimits,
// which the model file must say explicitly. Joint damping becomes a rotational or
// translational damper; joint friction is rejected.
#include <string>

#include "odyn/core/Types.h"
#include "odyn/system/Model.h"

namespace odyn {

struct UrdfPlacement {
  std::string prefix;                 ///< prepended to every link and joint name
  std::string base = "ground";        ///< body the root link is fixed to ("" leaves it free)
  Vec3 position = Vec3::Zero();       ///< root link frame in the base body's frame
  Quat orientation = Quat(1, 0, 0, 0);
  bool ignoreLimits = false;
};

/// Adds the URDF's links and joints to a model that is not finalized yet. Throws
/// InputError naming the file (and the link or joint) for anything it cannot represent.
void addUrdf(Model& model, const std::string& path, const UrdfPlacement& placement);

}  // namespace odyn
