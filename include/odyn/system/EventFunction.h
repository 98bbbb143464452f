#pragma once
// EventFunction: a switching function the integrators watch (an element's mode change, a
// user's stop condition). In the system layer: the system owns its elements' events.
#include <string>

#include "odyn/system/State.h"

namespace odyn {

class DynamicSystem;

/// A switching function g(t, q, v, modes); an event is a sign change of g. The handler may
/// change the modes (and velocities, for an impact); the integrator then restarts there.
class EventFunction {
 public:
  virtual ~EventFunction() = default;
  virtual std::string name() const = 0;
  /// Evaluated with the system's workspace holding the kinematics of the state.
  virtual double value(const State& state, const DynamicSystem& system) const = 0;
  /// Called at the located event time; returns true when it changed the model or state.
  virtual bool handle(State& state) = 0;
};

}  // namespace odyn
