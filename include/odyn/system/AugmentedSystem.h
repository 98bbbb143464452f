#pragma once
// Eq. 7: the augmented system [M Phi_q^T; Phi_q 0][vdot; lambda] = [Q; gamma] over the
// active (independent) constraint rows, factored dense (Eigen LU) or sparse (KLU).
#include <memory>
#include <vector>

#include "odyn/core/Types.h"
#include "odyn/system/Model.h"
#include "odyn/system/Workspace.h"

namespace odyn {

enum class LinearAlgebra { Dense, Sparse };

class AugmentedSolver {
 public:
  virtual ~AugmentedSolver() = default;
  /// Prepares storage and, for sparse, the pattern and symbolic analysis. Call again
  /// whenever the active row set changes.
  virtual void analyzePattern(const Model& model, const Workspace& ws) = 0;
  /// Fills the matrix from ws.eqs and factors it. Throws AnalysisError when singular.
  virtual void factorize(const Model& model, const Workspace& ws) = 0;
  /// Solves in place: rhs = [Q; gamma_active] on entry, [vdot; lambda_active] on exit.
  virtual void solve(Vec& rhs) = 0;
  /// 6 n + active rows.
  int size() const { return n_; }
  /// Reciprocal condition estimate of the last factorization (1 before any).
  double rcond() const { return rcond_; }

 protected:
  /// True when the pattern was prepared for a different active row set.
  bool stale(const Workspace& ws) const { return ws.activeRow != mask_; }
  int n_ = 0;
  double rcond_ = 1;
  std::vector<char> mask_;  ///< the active rows the pattern was prepared for
};

std::unique_ptr<AugmentedSolver> makeAugmentedSolver(LinearAlgebra kind);

}  // namespace odyn
