#pragma once
// Model: owns the elements, gives each its index and offsets once (the paper's Fig. 2
// lifecycle), and is immutable afterwards. Mutable numbers live in State and Workspace.
#include <memory>
#include <string>
#include <vector>

#include "odyn/core/Types.h"
#include "odyn/elements/ElementDirectory.h"
#include "odyn/math/TimeFunction.h"
#include "odyn/multibody/Body.h"
#include "odyn/multibody/Constraint.h"
#include "odyn/multibody/Force.h"
#include "odyn/multibody/Sensor.h"
#include "odyn/powertrain/PowertrainElement.h"
#include "odyn/system/State.h"

namespace odyn {

class Model final : public ElementDirectory {
 public:
  /// An empty model holding only the ground body, named "ground".
  Model();
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  Body& ground() { return *bodies_.front(); }
  /// Adds a moving body. Names must be unique across all elements and contain no '.'.
  Body& addBody(const std::string& name, const BodyProperties& properties);
  /// Adds a point mass (3 coordinates; see Body). Same naming rules.
  Body& addPointMass(const std::string& name, const PointMassProperties& properties);
  /// Adds an element (takes ownership); returns a reference to it.
  template <class T, class... Args>
  T& add(Args&&... args) {
    auto owned = std::make_unique<T>(std::forward<Args>(args)...);
    T& ref = *owned;
    adopt(std::move(owned));
    return ref;
  }
  void adopt(std::unique_ptr<Constraint> c);
  void adopt(std::unique_ptr<Force> f);
  void adopt(std::unique_ptr<PowertrainElement> e);
  void adopt(std::unique_ptr<Sensor> s);
  /// An element a registry factory made: a constraint, force, sensor or powertrain element.
  void adoptElement(std::unique_ptr<PObject> element);

  /// Runs the lifecycle: Index_initialize (bodies and constraint rows get offsets),
  /// Resolve_Ref (elements find their markers), Initialize (elements check their data).
  /// Throws ModelError naming the first offending element. Call once, before analysis.
  void finalize();
  /// Declares an interval in which one of the model's inputs varies (a time function's
  /// features): the integrators stop at its ends and limit their step inside it.
  void addInputFeature(const TimeFeature& f);
  const std::vector<TimeFeature>& inputFeatures() const { return inputFeatures_; }
  bool finalized() const { return finalized_; }

  /// Moving bodies (ground excluded).
  int numBodies() const { return static_cast<int>(bodies_.size()) - 1; }
  int numCoordinates() const { return numCoordinates_; }
  int numVelocities() const override { return numVelocities_; }
  /// Moving bodies with rotational coordinates (each has an Euler-parameter normalization).
  int numRotatingBodies() const { return numRotating_; }
  /// All constraint equations, redundant ones included.
  int numEquations() const { return numEquations_; }
  /// Powertrain states z and constraint rows (all, active or not).
  int numPowertrainStates() const { return numPtStates_; }
  int numPowertrainRows() const { return numPtRows_; }
  const std::vector<std::unique_ptr<PowertrainElement>>& powertrain() const { return powertrain_; }
  Vec initialPowertrainStates() const;
  /// Discrete states (modes) of all elements.
  int numModes() const { return numModes_; }
  std::vector<int> initialModes() const;

  /// bodies()[0] is ground; body k has index() == k.
  const std::vector<std::unique_ptr<Body>>& bodies() const override { return bodies_; }
  const std::vector<std::unique_ptr<Constraint>>& constraints() const { return constraints_; }
  const std::vector<std::unique_ptr<Force>>& forces() const override { return forces_; }
  /// The elements' dataWarning()s, as "<kind> '<name>': <warning>", after finalize().
  const std::vector<std::string>& dataWarnings() const { return dataWarnings_; }
  const std::vector<std::unique_ptr<Sensor>>& sensors() const { return sensors_; }
  /// First global row of constraint c's equations.
  int rowOffset(std::size_t c) const { return rowOffsets_[c]; }
  /// The constraint and local equation owning global row r.
  std::pair<const Constraint*, int> rowOwner(int r) const;

  const Body* findBody(const std::string& name) const override;
  Body* findBody(const std::string& name);
  /// The marker a reference names; throws ModelError naming `referrer` when it is missing.
  const Marker& resolveMarker(const MarkerRef& ref, const PObject& referrer) const override;
  const PObject* findElement(const std::string& name) const override;

  /// q and v from the bodies' initial data (q: [r, p] per body; v: [rdot, omega']).
  Vec initialCoordinates() const;
  Vec initialVelocities() const;
  /// t = 0 with the initial coordinates, velocities and modes (not yet assembled).
  State initialState() const {
    return State{0.0, initialCoordinates(), initialVelocities(), initialModes(), initialPowertrainStates()};
  }

 private:
  void checkName(const std::string& name) const;
  void chooseConstraintModes(std::vector<int>& modes) const;
  Body& place(std::unique_ptr<Body> body);
  void requireOpen() const;
  std::vector<std::unique_ptr<Body>> bodies_;
  std::vector<std::unique_ptr<Constraint>> constraints_;
  std::vector<std::unique_ptr<Force>> forces_;
  std::vector<std::unique_ptr<Sensor>> sensors_;
  std::vector<std::unique_ptr<PowertrainElement>> powertrain_;
  int numPtStates_ = 0, numPtRows_ = 0;
  int numCoordinates_ = 0, numVelocities_ = 0, numRotating_ = 0;
  std::vector<int> rowOffsets_;
  int numEquations_ = 0;
  int numModes_ = 0;
  bool finalized_ = false;
  std::vector<std::string> dataWarnings_;
  std::vector<TimeFeature> inputFeatures_;
};

}  // namespace odyn
