#pragma once
// PowertrainElement: a component of the relative-coordinate powertrain (the paper's
// section 2.2, after Moskwa & Munns). Each element owns a few states z: shaft speeds, which
// have an inertia and receive torques, and first-order states (lags, integrators), whose rate
// it gives directly. Rigid ties between shafts are state-rate constraint rows
// Psi zdot = gamma with a multiplier that is the internal torque in N m; the reaction
// coefficients R may differ from Psi (transmission efficiency). The powertrain assembles
//   [M_z  R^T] [zdot  ]   [f    ]
//   [Psi  0  ] [lambda] = [gamma]   (eq. 8, weighted by the shaft inertias)
// Elements refer to each other by name and read each other's variables through typed
// references resolved once (the paper's Resolve_Ref).
#include <string>
#include <vector>

#include "odyn/core/PObject.h"
#include "odyn/core/Types.h"
#include "odyn/elements/ElementDirectory.h"
#include "odyn/multibody/Force.h"

namespace odyn {

class Body;
class PowertrainElement;

/// What an element sees when it evaluates: time, all powertrain states, modes, and the
/// multipliers of the last solve (for switching functions and outputs).
struct PowertrainContext {
  double t = 0.0;
  const Vec* z = nullptr;
  const std::vector<int>* modes = nullptr;
  const Vec* lambda = nullptr;   ///< powertrain multipliers, by global row (0 when inactive)
  const Vec* zdot = nullptr;     ///< state rates of the last solve (may be null)
  /// Multibody-supplied quantities for coupled models (wheel spin rates etc.), by slot.
  const Vec* external = nullptr;
  /// The bodies' kinematics, in a model with bodies (null otherwise).
  const KinematicsView* bodies = nullptr;

  double state(int index) const { return (*z)[index]; }
  int mode(int slot) const { return (*modes)[static_cast<std::size_t>(slot)]; }
  double multiplier(int row) const { return lambda ? (*lambda)[row] : 0.0; }
  double rate(int index) const { return zdot ? (*zdot)[index] : 0.0; }
};

/// Accumulates f: torques (N m) on shaft-speed states, rates on first-order states.
class RateAccumulator {
 public:
  explicit RateAccumulator(Vec& f) : f_(f) {}
  void add(int stateIndex, double value) { f_[stateIndex] += value; }

 private:
  Vec& f_;
};

/// Writes one element's constraint rows in global state indices.
class PowertrainRowWriter {
 public:
  /// Coefficient of state `index` in row `row` (local to the element): psi is the kinematic
  /// coefficient (Psi), reaction the coefficient of the multiplier in that state's equation (R).
  virtual void coefficient(int row, int index, double psi, double reaction) = 0;
  /// Right side gamma of Psi zdot = gamma for the row.
  virtual void gamma(int row, double value) = 0;
  /// The row's position-level value g (Psi z = 0 in rate form; its drift is projected out).
  virtual void value(int row, double g) = 0;
  /// Coefficients of a body's velocities (rdot, omega') in the row: psi in the kinematic
  /// row, reaction in the body's equations of motion. Such a row couples the powertrain with
  /// the multibody system (eq. 9).
  virtual void bodyCoefficient(int row, const Body& body, const Row6& psi, const Row6& reaction) = 0;

 protected:
  ~PowertrainRowWriter() = default;
};

class PowertrainElement : public PObject {
 public:
  using PObject::PObject;

  // ---- States -------------------------------------------------------------------------
  virtual int numStates() const { return 0; }
  virtual std::string stateName(int k) const;
  virtual std::string stateUnit(int k) const;
  /// > 0: the state is a shaft speed (rad/s) or a body speed (m/s) with this inertia
  /// (kg m^2 or kg); 0: a first-order state whose rate computeRates() gives.
  virtual double stateInertia(int /*k*/) const { return 0.0; }
  virtual void initialStates(double* z0) const;
  /// A quadrature state (energy bookkeeping): its rate is given by quadratureRate() after the
  /// solve, so it may use the multipliers and the other states' rates.
  virtual bool isQuadrature(int /*k*/) const { return false; }
  virtual double quadratureRate(const PowertrainContext& /*solved*/, int /*k*/) const { return 0.0; }
  /// Global index of local state k (assigned by the model).
  int stateIndex(int k) const { return stateOffset_ + k; }

  /// Adds this element's torques and rates.
  virtual void computeRates(const PowertrainContext& /*ctx*/, RateAccumulator& /*f*/) const {}

  // ---- Constraint rows ----------------------------------------------------------------
  virtual int numRows() const { return 0; }
  /// Whether local row k is active in the current modes (a clutch row only while locked).
  virtual bool rowActive(const PowertrainContext& /*ctx*/, int /*k*/) const { return true; }
  virtual void writeRows(const PowertrainContext& /*ctx*/, PowertrainRowWriter& /*w*/) const {}
  /// Global index of local row k.
  int rowIndex(int k) const { return rowOffset_ + k; }

  /// Whether the element's rows involve body velocities (a final drive tied to wheels).
  virtual bool couplesBodies() const { return false; }
  /// Whether the element applies loads to bodies (force coupling, e.g. compliant half-shafts),
  /// and those loads at the context's states and body kinematics.
  virtual bool loadsBodies() const { return false; }
  virtual void addBodyLoads(const PowertrainContext& /*ctx*/, ForceAccumulator& /*acc*/) const {}
  /// The bodies whose kinematics the element's rates, rows or loads read, and which it loads
  /// (the sparsity pattern of implicit integrators). Quadrature rates are not counted: no
  /// other equation depends on a quadrature state, so their coupling may be left out of the
  /// iteration matrix (a work meter reads every body).
  virtual std::vector<const Body*> bodiesRead() const { return {}; }
  /// Energy stored in the element's compliance (J), for energy balances.
  virtual double potentialEnergy(const PowertrainContext& /*ctx*/) const { return 0.0; }

  // ---- Events ---------------------------------------------------------------------------
  /// Switching functions; an event is a sign change. Evaluated with the multipliers of the
  /// solve at the same state.
  virtual int numSwitchingFunctions() const { return 0; }
  virtual double switchingFunction(const PowertrainContext& /*ctx*/, int /*k*/) const { return 1.0; }
  /// Handles switching function k's event: may change this element's modes. Returns a
  /// short description for the event log.
  virtual std::string handleEvent(const PowertrainContext& /*ctx*/, int /*k*/, std::vector<int>& /*modes*/) const {
    return "";
  }

  /// After any event, with the system solved under the new modes: the element may correct
  /// its modes when they are inconsistent (a lock whose torque exceeds the capacity).
  virtual void validateModes(const PowertrainContext& /*ctx*/, std::vector<int>& /*modes*/) const {}

  // ---- Output channels ----------------------------------------------------------------
  virtual int numChannels() const { return 0; }
  virtual std::string channelName(int /*k*/) const { return ""; }
  virtual std::string channelUnit(int /*k*/) const { return ""; }
  virtual double channelValue(const PowertrainContext& /*ctx*/, int /*k*/) const { return 0.0; }

 protected:
  /// For resolveReferences(): the powertrain element named `name` of type T, or a
  /// ModelError naming this element.
  template <class T>
  const T& require(const ElementDirectory& model, const std::string& name, const char* what) const;

 private:
  friend class Model;
  int stateOffset_ = 0;
  int rowOffset_ = 0;
};

/// Looks up a powertrain element by name (null if absent).
const PowertrainElement* findPowertrainElement(const ElementDirectory& model, const std::string& name);

template <class T>
const T& PowertrainElement::require(const ElementDirectory& model, const std::string& name, const char* what) const {
  const PowertrainElement* e = findPowertrainElement(model, name);
  if (!e) fail(std::string("refers to ") + what + " '" + name + "', which does not exist");
  const T* t = dynamic_cast<const T*>(e);
  if (!t) fail(std::string("'") + name + "' is a " + std::string(e->kind()) + ", not a " + what);
  return *t;
}

}  // namespace odyn
