#pragma once
// ElementDirectory: what an element may look up while it resolves its references (the
// paper's Resolve_Ref): markers, bodies, forces and other elements by name. The model
// implements it; elements see only this interface, so no element layer depends on the
// system layer that owns the model.
#include <memory>
#include <string>
#include <vector>

#include "odyn/core/MarkerRef.h"

namespace odyn {

class Body;
class Force;
class PObject;
struct Marker;

class ElementDirectory {
 public:
  virtual ~ElementDirectory() = default;
  /// The marker a reference names; throws ModelError naming `referrer` when it is missing.
  virtual const Marker& resolveMarker(const MarkerRef& ref, const PObject& referrer) const = 0;
  virtual const Body* findBody(const std::string& name) const = 0;
  /// bodies()[0] is ground.
  virtual const std::vector<std::unique_ptr<Body>>& bodies() const = 0;
  virtual const std::vector<std::unique_ptr<Force>>& forces() const = 0;
  /// Any element (constraint, force, sensor, powertrain element) by name; null if absent.
  virtual const PObject* findElement(const std::string& name) const = 0;
  virtual int numVelocities() const = 0;
};

}  // namespace odyn
