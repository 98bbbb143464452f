#pragma once
// Capabilities: what a powertrain element may ask of a peer it refers to by name. Elements
// depend on these small interfaces, never on a peer's concrete kind, so any element that
// offers the capability can stand in (a torque converter for the wet clutch, a multibody
// vehicle for the lumped one). A reference is checked once, in resolveReferences(), with
// PowertrainElement::require<Capability>, which names both elements when it does not fit.
#include <string>
#include <vector>

namespace odyn {

struct PowertrainContext;

/// Owns shaft (or body) speed states that others can tie to, load or read: a port name
/// selects one ("" is the element's main shaft). The index is resolved once and is the
/// state's position in the assembled powertrain vector.
class SpeedSource {
 public:
  virtual ~SpeedSource() = default;
  virtual int speedIndex(const std::string& port) const = 0;
};

/// Joins two speeds and can lock them together (a wet clutch, a lock-up clutch).
class PressureSource;

class LockableCoupling {
 public:
  virtual ~LockableCoupling() = default;
  virtual bool locked(const PowertrainContext& ctx) const = 0;
  /// The source of the apply pressure, for a coupling that takes one (null otherwise).
  virtual const PressureSource* pressureSource() const { return nullptr; }
};

/// The driver's commands, each 0..1: accelerator pedal and brake.
class DriverCommand {
 public:
  virtual ~DriverCommand() = default;
  virtual double pedal(const PowertrainContext& ctx) const = 0;
  virtual double brake(const PowertrainContext& ctx) const = 0;
};

/// The forward speed of a vehicle (m/s), which a speed-following driver tracks.
class VehicleSpeedSignal {
 public:
  virtual ~VehicleSpeedSignal() = default;
  virtual double forwardSpeed(const PowertrainContext& ctx) const = 0;
};

/// The throttle opening an engine's torque map is read at (0..1), idle governor included.
class ThrottleSignal {
 public:
  virtual ~ThrottleSignal() = default;
  virtual double opening(const PowertrainContext& ctx) const = 0;
};

/// The apply pressure of a friction coupling (Pa). The coupling tells its source when it
/// locks; the source decides what that means for its own modes (an actuator that latches
/// full pressure), so no element writes another's modes.
class PressureSource {
 public:
  virtual ~PressureSource() = default;
  virtual double pressure(const PowertrainContext& ctx) const = 0;
  virtual void onCouplingLocked(std::vector<int>& /*modes*/) const {}
};

}  // namespace odyn
