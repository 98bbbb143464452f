#pragma once
// Constraint: holonomic equations Phi(q, t) = 0 among a few bodies; MarkerConstraint: between
// the markers of two bodies (every joint and driver).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "odyn/core/PObject.h"
#include "odyn/core/Types.h"
#include "odyn/multibody/BodyKinematics.h"
#include "odyn/multibody/Marker.h"

namespace odyn {

/// The most equations one constraint element contributes (a fixed joint).
inline constexpr int kMaxConstraintEquations = 6;
/// The most bodies one constraint's equations involve (a coupler of two joints).
inline constexpr int kMaxConstraintBodies = 4;

/// One constraint element's equations, written locally: Jacobian blocks with respect to
/// its own bodies' virtual displacements (delta r, delta pi'), jac[k] on body(k).
/// Fixed-capacity storage, so evaluating never allocates.
struct ConstraintEquations {
  using ColVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxConstraintEquations, 1>;
  using Block = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor, kMaxConstraintEquations, 6>;
  ColVec phi;    ///< Phi
  ColVec nu;     ///< right side of Phi_q v = nu  (= -Phi_t)
  ColVec gamma;  ///< right side of Phi_q vdot = gamma
  Block jac[kMaxConstraintBodies];  ///< dPhi / d(delta r, delta pi') of body(k)

  void resize(int m) {
    phi.resize(m); nu.resize(m); gamma.resize(m);
    for (Block& b : jac) b.setZero(m, 6);
  }
};

/// What a constraint reads when it is evaluated: every body's kinematics (by body index)
/// and the discrete states (modes).
struct ConstraintContext {
  const std::vector<BodyKinematics>& kin;
  const std::vector<int>& modes;
  const BodyKinematics& of(const Body& b) const;
};

/// A joint's relative coordinate (a revolute's angle, a translational joint's travel): its
/// value, its rate, and its acceleration as dI vdot_i + dJ vdot_j + ddot0, with dI, dJ its
/// Jacobian blocks (delta r, delta pi') on the joint's bodies i = body(0) and j = body(1).
struct JointCoordinate {
  double value = 0, rate = 0, ddot0 = 0;
  Row6 dI = Row6::Zero(), dJ = Row6::Zero();
};

/// Holonomic equations Phi(q, t) = 0 among up to kMaxConstraintBodies bodies. Subclasses write
/// their equations through evaluate(); the system maps them to global rows and columns.
class Constraint : public PObject {
 public:
  using PObject::PObject;

  /// Number of scalar equations.
  virtual int numEquations() const = 0;
  /// The bodies the equations involve, distinct (ground may be one); out.jac[k] is on body(k).
  virtual int numBodies() const = 0;
  virtual const Body& body(int k) const = 0;
  /// Evaluates Phi, its Jacobian blocks, nu and gamma at time t. The out argument is
  /// already sized to numEquations().
  virtual void evaluate(const ConstraintContext& ctx, double t, ConstraintEquations& out) const = 0;
  /// Human-readable name of equation k, used in DOF and redundancy reports.
  virtual std::string equationName(int k) const = 0;
  /// True for drivers (rheonomic equations that prescribe motion).
  virtual bool isDriver() const { return false; }
  /// What it connects, for listings ("ground.O -> arm.p").
  virtual std::string connection() const = 0;
  /// The marker whose reaction the results report (marker I of a joint); nullptr when the
  /// element has none (a coupler: its load on its first moving body is reported instead).
  virtual const Marker* reactionMarker() const { return nullptr; }

  /// The relative coordinates the joint leaves free (joint-space result channels): none by
  /// default. An angle is measured in (-pi, pi] about marker I's h axis from f_I to f_J; a
  /// travel is J's origin along one of marker I's axes.
  virtual int numJointCoordinates() const { return 0; }
  /// "angle", "travel", "travel_x", "travel_y".
  virtual std::string jointCoordinateName(int /*k*/) const { return ""; }
  virtual bool jointCoordinateIsAngle(int /*k*/) const { return false; }
  virtual JointCoordinate jointCoordinate(const ConstraintContext& /*ctx*/, int /*k*/) const { return {}; }

  /// What the element imposes as a function of time, as result channels "<name>.<imposed>"
  /// (a driver's target and its rate): none by default.
  virtual int numImposedValues() const { return 0; }
  virtual std::string imposedName(int /*k*/) const { return ""; }
  virtual std::string imposedUnit(int /*k*/) const { return ""; }
  virtual double imposedValue(double /*t*/, int /*k*/) const { return 0.0; }

  /// Switching functions whose sign changes the integrators locate as events ("<name>#k");
  /// handleEvent() then updates the element's modes (a revolution count). chooseModes()
  /// sets the modes from a configuration (the start), so that none is at its switching point.
  virtual int numSwitchingFunctions() const { return 0; }
  virtual double switchingFunction(const ConstraintContext& /*ctx*/, int /*k*/) const { return 1.0; }
  virtual void handleEvent(const ConstraintContext& /*ctx*/, int /*k*/, std::vector<int>& /*modes*/) const {}
  virtual void chooseModes(const ConstraintContext& /*ctx*/, std::vector<int>& /*modes*/) const {}
};

/// A constraint between marker I (on body i) and marker J (on body j): every joint and
/// driver. Subclasses write their equations from the two bodies' kinematics.
class MarkerConstraint : public Constraint {
 public:
  MarkerConstraint(std::string name, MarkerRef markerI, MarkerRef markerJ);

  int numBodies() const final { return 2; }
  const Body& body(int k) const final { return k == 0 ? bodyI() : bodyJ(); }
  /// evaluatePair() on the two bodies' kinematics; an element whose equations read its modes
  /// (the screw joint's revolution window) adds to it.
  void evaluate(const ConstraintContext& ctx, double t, ConstraintEquations& out) const override;
  /// The equations from body i's and body j's kinematics (out.jac[0] on i, jac[1] on j).
  virtual void evaluatePair(const BodyKinematics& ki, const BodyKinematics& kj, double t,
                            ConstraintEquations& out) const = 0;
  JointCoordinate jointCoordinate(const ConstraintContext& ctx, int k) const final;
  /// The k-th joint coordinate from the two bodies' kinematics.
  virtual JointCoordinate pairCoordinate(const BodyKinematics& /*ki*/, const BodyKinematics& /*kj*/, int /*k*/) const {
    return {};
  }
  std::string connection() const override { return refI_.str() + " -> " + refJ_.str(); }
  const Marker* reactionMarker() const override { return markerI_; }

  const Marker& markerI() const { return *markerI_; }
  const Marker& markerJ() const { return *markerJ_; }
  const Body& bodyI() const;
  const Body& bodyJ() const;
  const MarkerRef& markerRefI() const { return refI_; }
  const MarkerRef& markerRefJ() const { return refJ_; }

  void resolveReferences(const ElementDirectory& model) override;

 private:
  MarkerRef refI_, refJ_;
  const Marker* markerI_ = nullptr;
  const Marker* markerJ_ = nullptr;
};

}  // namespace odyn
