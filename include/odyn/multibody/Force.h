#pragma once
// Force: an element that applies generalized forces Q to bodies.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "odyn/core/PObject.h"
#include "odyn/core/Types.h"
#include "odyn/multibody/BodyKinematics.h"
#include "odyn/multibody/Marker.h"
#include "odyn/multibody/VisualShape.h"

namespace odyn {

class Body;

/// Collects the generalized forces Q = [F (global); n' (body frame)] per body. Loads on
/// ground are dropped (ground has no coordinates). Forces see bodies, never offsets.
class ForceAccumulator {
 public:
  explicit ForceAccumulator(Vec& Q) : Q_(Q) {}
  /// A force F (global) at body-frame point s of body b (with the moment s x A^T F).
  void addForceAtPoint(const BodyKinematics& b, const Vec3& s, const Vec3& F);
  /// A pure torque, global components.
  void addTorqueGlobal(const BodyKinematics& b, const Vec3& T);
  /// A pure torque, body-frame components.
  void addTorqueBody(const BodyKinematics& b, const Vec3& T_body);

 private:
  Vec& Q_;
};

/// Read access to the kinematics of every body, for force elements.
/// Read access to the kinematics of every body and to the discrete modes, for force elements.
class KinematicsView {
 public:
  KinematicsView(const std::vector<BodyKinematics>& k, const std::vector<int>& modes)
      : k_(k), modes_(modes) {}
  const BodyKinematics& of(const Body& b) const;
  const std::vector<BodyKinematics>& all() const { return k_; }
  int mode(int slot) const { return modes_[static_cast<std::size_t>(slot)]; }
  /// Body accelerations vdot = [rddot (global); omegadot' (body)] per body, when the caller
  /// has them (result output); sensors read them through pointAcceleration.
  void setAccelerations(const Vec* vdot) { vdot_ = vdot; }
  /// Global acceleration of body-frame point s of b (zero when no accelerations are set).
  Vec3 pointAcceleration(const BodyKinematics& b, const Vec3& s) const;

 private:
  const std::vector<BodyKinematics>& k_;
  const std::vector<int>& modes_;
  const Vec* vdot_ = nullptr;
};

class Force : public PObject {
 public:
  using PObject::PObject;
  /// Adds this element's loads at time t.
  virtual void addForces(const KinematicsView& kin, double t, ForceAccumulator& acc) const = 0;
  /// Potential energy stored by the element (J); 0 for non-conservative elements.
  virtual double potentialEnergy(const KinematicsView& /*kin*/, double /*t*/) const { return 0.0; }
  /// Whether the element's loads couple bodies (a load on one body depending on another's
  /// state), and which. Implicit integrators use it for the Jacobian's sparsity pattern.
  /// The default, for elements that do not say, couples every body with every other.
  virtual bool couplesAllBodies() const { return true; }
  virtual std::vector<const Body*> coupledBodies() const { return {}; }

  /// Output channels (the element's own quantities, written to the results).
  virtual int numChannels() const { return 0; }
  virtual std::string channelName(int /*k*/) const { return ""; }
  virtual std::string channelUnit(int /*k*/) const { return ""; }
  virtual double channelValue(const KinematicsView& /*kin*/, double /*t*/, int /*k*/) const { return 0.0; }

  /// Geometry the element draws (a tire its wheel), for animations; nothing by default.
  virtual std::vector<BodyShape> visualShapes() const { return {}; }

  /// Switching functions the integrators locate as events and restart at (a stop's contact
  /// and release): a sign change of switchingFunction(kin, t, k) is an event named
  /// "<element>#k". They change no mode: the restart is what keeps the step control honest
  /// across the kink.
  virtual int numSwitchingFunctions() const { return 0; }
  virtual double switchingFunction(const KinematicsView& /*kin*/, double /*t*/, int /*k*/) const { return 0.0; }

 protected:
  /// For elements that exert a torque on the marker's body (call in initialize()): a point
  /// mass has no rotation to take it, so the model is refused rather than the torque lost.
  void requireRotating(const Marker& marker) const;
};

/// A force element acting between two markers (spring-dampers, bushings, joint torques).
class MarkerPairForce : public Force {
 public:
  MarkerPairForce(std::string name, MarkerRef markerI, MarkerRef markerJ);
  const Marker& markerI() const { return *mI_; }
  const Marker& markerJ() const { return *mJ_; }
  void resolveReferences(const ElementDirectory& model) override;
  bool couplesAllBodies() const override { return false; }
  std::vector<const Body*> coupledBodies() const override { return {mI_->body, mJ_->body}; }

 private:
  MarkerRef refI_, refJ_;
  const Marker* mI_ = nullptr;
  const Marker* mJ_ = nullptr;
};

}  // namespace odyn
