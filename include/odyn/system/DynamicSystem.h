#pragma once
// DynamicSystem: what integrators see of a model. It evaluates eq. 7 and the constraint
// functions, and maps between the velocity form (rdot, omega') the elements use and the
// r-p form (r, p and their time derivatives) in which positions are integrated. The
// integrators know nothing of element kinds.
#include <Eigen/LU>
#include <memory>
#include <utility>
#include <vector>

#include "odyn/core/Types.h"
#include "odyn/math/SparseLu.h"
#include "odyn/system/AugmentedSystem.h"
#include "odyn/system/DofAnalysis.h"
#include "odyn/system/Model.h"
#include "odyn/system/PowertrainAssembly.h"
#include "odyn/system/State.h"
#include "odyn/system/Workspace.h"

namespace odyn {

class EventFunction;

class DynamicSystem {
 public:
  DynamicSystem(const Model& model, LinearAlgebra linearAlgebra);
  ~DynamicSystem();

  const Model& model() const { return model_; }
  Workspace& workspace() { return ws_; }
  const Workspace& workspace() const { return ws_; }

  int nq() const { return model_.numCoordinates(); }
  int nv() const { return model_.numVelocities(); }
  /// Independent (active) constraint rows.
  int nc() const { return ws_.numActive; }
  /// Position-level rows in r-p form: the active constraints and one normalisation per body.
  int nPositionRows() const { return nc() + model_.numRotatingBodies(); }

  /// Powertrain states (eq. 8), after the multibody coordinates in the integrators' vectors.
  int nz() const { return pt_.nz(); }
  PowertrainAssembly& powertrain() { return pt_; }
  /// zdot and the powertrain multipliers (by global row) at (t, z) with the current modes
  /// (a model without rows coupled to bodies).
  void powertrainRates(double t, const Vec& z, Vec& zdot, Vec& lambda);
  /// Removes the drift of the active powertrain rows from the speed states (rows coupled to
  /// bodies read the bodies' kinematics last evaluated).
  void projectPowertrain(double t, Vec& z);
  /// Same, at the bodies' state (q, v).
  void projectPowertrain(double t, const Vec& q, const Vec& v, Vec& z);

  /// Everything at once, eq. 9: body accelerations and active multipliers, powertrain rates
  /// and multipliers (by global row). Rows that tie powertrain speeds to body velocities are
  /// solved by block elimination over the factorizations of eq. 7 and eq. 8.
  void rates(double t, const Vec& q, const Vec& v, const Vec& z, Vec& vdot, Vec& lambda, Vec& zdot, Vec& lambdaPt);
  bool coupled() const { return pt_.hasCouplingRows() && nv() > 0; }
  /// The coupling rows' reaction on the bodies, R_q^T lambda_pt (nv entries), from the last rates() or linearization.
  void addCouplingReactions(const Vec& lambdaPt, Vec& out) const;

  /// One switching function of a powertrain element, as an integrator event.
  class ElementEvent;
  /// The switching functions the model's elements declare, as events (owned by the system).
  std::vector<EventFunction*> elementEvents();

  void setModes(const std::vector<int>& modes) { ws_.modes = modes; }
  const std::vector<int>& modes() const { return ws_.modes; }

  /// Chooses the independent constraint rows at (t, q) and re-prepares the linear solver.
  DofReport selectIndependentRows(double t, const Vec& q);
  /// Chooses the rows anew at (t, q); true when the kept set changed (an overconstrained
  /// loop whose redundant rows moved with the pose). `dropped` gets the dropped equations.
  bool reselectRows(double t, const Vec& q, std::string* dropped = nullptr);
  /// For a model with redundant rows, at a point where its loops have moved on: a fresh
  /// choice of rows replaces the kept one when its weakest row is more than twice as
  /// independent (the redundant direction of a revolute's position rows turns with the
  /// vehicle's yaw). True when the rows changed; `dropped` gets the dropped equations.
  bool switchToBetterRows(double t, const Vec& q, std::string* dropped = nullptr);
  /// The independence of the weakest row of a fresh choice of rows at (t, q) (1: none is
  /// weak); the active rows are left as they were.
  double freshChoiceIndependence(double t, const Vec& q);
  /// Makes the rows of `mask` (one entry per row) the active ones.
  void useRows(const std::vector<char>& mask);
  /// Reciprocal condition estimate of eq. 7's matrix at its last factorization.
  double eq7Rcond() const;

  /// The applied loads Q in the workspace at time t for the kinematics evaluated last: the
  /// force elements' and, with powertrain states z, the powertrain's loads on the bodies.
  void evaluateAppliedLoads(double t, const Vec* z);

  /// Eq. 7 at (t, q, v): vdot (nv) and the active multipliers (nc), with the powertrain's
  /// body loads at z when given. Throws AnalysisError when the augmented matrix is singular.
  void accelerations(double t, const Vec& q, const Vec& v, Vec& vdot, Vec& lambda, const Vec* z = nullptr);

  /// g = [Phi (active rows); (p^T p - 1)/2 per body] and, if G is given, its Jacobian with
  /// respect to q = [r; p] (nPositionRows x nq).
  void positionConstraints(double t, const Vec& q, Vec& g, Mat* G);
  /// The same g, and the transpose of its Jacobian, sparse: Gt is nq x nPositionRows, a
  /// column per row of g. The pattern is built once per active row set; later calls fill
  /// the values in place without allocating.
  void positionConstraints(double t, const Vec& q, Vec& g, SparseMat& Gt);
  /// out += G_c(q)^T mu over the active constraint rows (no normalisation rows), from the
  /// constraint Jacobian blocks evaluated last.
  void addPositionJacobianTransposeTimes(const Vec& q, const Eigen::Ref<const Vec>& mu, Vec& out) const;
  /// The r-p Jacobian row of one body (7 entries) from its velocity-form row J (6 entries);
  /// for a point mass the first 3 (its coordinates) and zeros.
  Eigen::Matrix<double, 1, 7> positionJacobianRow(const Eigen::Ref<const Vec>& q, const Body& body, const Row6& J) const;
  /// Right side of G qdot = rhs: [nu (active); 0 per body].
  void velocityRhs(double t, const Vec& q, Vec& rhs);

  /// qdot = [rdot; 1/2 G(p)^T omega'] per body.
  void qdotFromV(const Vec& q, const Vec& v, Vec& qdot) const;
  /// v = [rdot; 2 G(p) pdot] per body.
  void vFromQdot(const Vec& q, const Vec& qdot, Vec& v) const;
  /// qddot = [rddot; 1/2 G(p)^T omegadot' - 1/4 |omega'|^2 p] per body.
  void qddotFromVdot(const Vec& q, const Vec& v, const Vec& vdot, Vec& qddot) const;

  /// Describes how close the constraint Jacobian at (t, q) is to singular, naming the
  /// equation nearest to dependence ("" when it is well conditioned).
  std::string diagnoseSingularity(double t, const Vec& q);

  /// How many eq. 7 solves met a singular augmented matrix and were done with the
  /// minimum-norm multipliers instead (singular configurations; SingularAccelerations.h).
  long singularSolves() const { return singularSolves_; }

  /// Below this reciprocal condition of eq. 7's matrix the minimum-norm solve is used.
  static constexpr double kSingularRcond = 1e-14;

  /// Largest |Phi| over every row (redundant ones included) and largest |Phi_q v - nu|.
  std::pair<double, double> violations(double t, const Vec& q, const Vec& v);
  /// The equations whose |Phi| exceeded `limit` at the last violations() call, named, with
  /// whether each was kept or dropped as redundant (up to 5 of them).
  std::string describeViolations(double limit) const;

 private:
  const Model& model_;
  Workspace ws_;
  PowertrainAssembly pt_;
  std::unique_ptr<KinematicsView> kinView_;
  PowertrainAssembly::Linearization lin_;
  std::vector<std::unique_ptr<EventFunction>> elementEvents_;
  // The last state the element events were evaluated at, and its solution: all switching
  // functions of one state share one solve of eq. 9.
  struct SolvedState {
    State state;
    Vec lambdaPt, zdot;
    Vec vdot, lambda;             ///< scratch of the solve
    std::vector<int> savedModes;  ///< scratch: the workspace's modes during the solve
    bool valid = false;
  } eventCache_;
  const SolvedState& solvedForEvents(const State& s);
  std::unique_ptr<AugmentedSolver> solver_;
  // The sparse position Jacobian's pattern: the active rows it was built for and, for each
  // entry forEachActiveBlock visits (7 per block) and each normalisation row (4 per body),
  // the index of its value in Gt.
  struct PositionPattern {
    std::vector<char> activeRows;
    std::vector<int> slots, outer, inner;
    bool built = false;
  } gtPattern_;
  void buildPositionPattern(SparseMat& Gt);
  bool holdsPositionPattern(const SparseMat& Gt) const;
  long singularSolves_ = 0;
  int firstRedundancy_ = -1;  ///< redundant rows of the first choice (selectIndependentRows)
  Vec rhs_, Jv_;
  // Zero velocities for the position-level evaluations (kept, so they do not allocate).
  mutable Vec zeroV_;
  const Vec& zeroVelocities() const {
    if (zeroV_.size() != nv()) zeroV_.setZero(nv());
    return zeroV_;
  }
  // Scratch of the coupled solve of eq. 9 (rates()): sized once, reused every call, so the
  // evaluation path does not allocate.
  struct CoupledScratch {
    std::vector<int> internal, coupling;  ///< active powertrain rows, without and with bodies
    Mat K, Xq, Xz, A;
    Vec b, y0, rq, rz, tz, rhs, lc, y;
    Eigen::PartialPivLU<Mat> luK, luA;
  } cs_;
};

}  // namespace odyn
