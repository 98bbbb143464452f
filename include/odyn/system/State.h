#pragma once
#include <vector>

#include "odyn/core/Types.h"

namespace odyn {

/// The model state: time, coordinates q (7 per body: r, p) and velocities v (6 per
/// body: rdot global, omega' body frame).
struct State {
  double t = 0.0;
  Vec q;
  Vec v;
  std::vector<int> modes;  ///< discrete states of the elements (Model::initialModes())
  Vec z;                   ///< powertrain states (Model::initialPowertrainStates())
};

}  // namespace odyn
