#pragma once
// A vehicle already moving: every body translates at the same velocity and every tire's wheel
// rolls without slip (spin = forward speed / loaded radius about its axle), then the velocity
// analysis makes the state consistent with the joints and drivers. For maneuvers that start
// at speed (step steer, bump, braking) after the static settle.
#include "odyn/system/Model.h"
#include "odyn/system/State.h"
#include "odyn/system/Workspace.h"

namespace odyn {

/// Sets state.v for a rigid translation at `velocity` (global) with rolling wheels.
void rollingStart(const Model& model, State& state, Workspace& ws, const Vec3& velocity);

}  // namespace odyn
