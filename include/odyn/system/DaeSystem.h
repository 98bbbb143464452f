#pragma once
// DaeSystem: the model's equations of motion as one implicit DAE F(t, y, y') = 0, owned by
// the system so that a DAE solver (IdaIntegrator) only drives it. In r-p coordinates,
// y = [q; v; lambda; mu; z; lambda_pt], in the stabilized index-2 form of Gear, Gupta &
// Leimkuhler (1985):
//     qdot - T(q) v - G(q)^T mu = 0,  M vdot + Phi_q^T lambda + R_q^T lambda_pt - Q = 0,
//     Phi_q v - nu = 0,               Phi(q, t) = 0;
// (an index-3 form, Phi = 0 alone, was measured and removed: docs/integrators.md, "Why
// IDA has one formulation")
// and the powertrain (eq. 8): J zdot + R^T lambda_pt - f = 0 for speeds, zdot - f = 0 for
// first-order states, the active powertrain rows g = 0 (lambda_pt; rows coupled to bodies
// give the R_q^T lambda_pt term). lambda, mu and lambda_pt are algebraic.
// The Jacobian dF/dy + cj dF/dy' is sparse (CSC): the blocks linear in qdot, vdot, lambda,
// mu written analytically; the q and v columns by finite differences over structurally
// independent column groups (a colouring of the bodies, from the model's topology).
#include <set>
#include <utility>
#include <vector>

#include "odyn/core/Types.h"
#include "odyn/system/DynamicSystem.h"
#include "odyn/system/PowertrainAssembly.h"
#include "odyn/system/State.h"

namespace odyn {

/// A compressed-sparse-column pattern (row indices sorted within each column).
struct CscPattern {
  std::vector<int> colPtr, rowIdx;
  int nnz() const { return static_cast<int>(rowIdx.size()); }
};

class DaeSystem {
 public:
  explicit DaeSystem(DynamicSystem& system);

  /// Sizes and offsets for the active constraint rows and the powertrain rows active in the
  /// current modes; call again when either changes (after an event, a row switch).
  void layout();
  int size() const { return n_; }
  int nq() const { return nq_; }
  int nv() const { return nv_; }
  int nc() const { return nc_; }
  int nz() const { return nz_; }
  int zOffset() const { return oz_; }
  /// The powertrain rows (global indices) whose multipliers follow z in y.
  const std::vector<int>& ptRows() const { return ptRows_; }
  /// q, v and z are differential, the multipliers algebraic.
  bool isDifferential(int k) const;

  /// F(t, y, y'); throws AnalysisError where the model cannot be evaluated.
  void residual(double t, const double* y, const double* yp, double* F);
  /// Consistent y and y' at an assembled state (eq. 9 gives vdot and the multipliers).
  void consistentValues(State& state, double* y, double* yp);
  /// The state (q, v, z; the current modes) that y holds at t.
  void stateOf(double t, const double* y, State& s) const;

  /// Builds the Jacobian's pattern and column groups; after layout().
  void buildPattern();
  const CscPattern& pattern() const { return pattern_; }
  int colours() const { return ncolors_; }
  /// dF/dy + cj dF/dy' at (t, y, y') where F = F(t, y, y'), into `values` (pattern order).
  void jacobian(double t, double cj, const double* y, const double* yp, const double* F, double* values);

 private:
  void powertrainResidual(double t, const double* y, const double* yp, double* F);
  // The Jacobian's pattern from the topology.
  struct BodyTopology {
    std::vector<std::set<int>> neighbours;      ///< closed: bodies sharing a constraint or a coupling
    std::vector<std::vector<int>> rowsOfBody;   ///< active constraint rows touching each body
    std::vector<char> powertrainBody;           ///< read or loaded by the powertrain
  };
  BodyTopology bodyTopology();
  std::vector<int> powertrainDependentRows() const;
  void fillPattern(const BodyTopology& topo, const std::vector<int>& ptDependentRows);
  void colourBodies(const std::vector<std::set<int>>& neighbours);

  DynamicSystem& sys_;
  int nq_ = 0, nv_ = 0, nc_ = 0, nz_ = 0, oz_ = 0, n_ = 0;
  std::vector<int> ptRows_;
  PowertrainAssembly::Linearization lin_;
  Vec zv_, zpv_, lamFull_;
  Vec qv_, vv_, qdot_, tmp_, tmpv_, Jv_;
  std::vector<std::vector<int>> rowBodies_;
  CscPattern pattern_;
  std::vector<int> color_;
  int ncolors_ = 0;
  Vec Fp_, Fb_, yw_;
  std::vector<std::pair<int, double>> perturbed_;  // the columns a colour perturbs (column, step)
};

}  // namespace odyn
