#pragma once
// Degrees of freedom and redundant constraints: the rank of Phi_q from a sparse QR, the
// redundant rows (when there are any) by a column-pivoted QR of its unit rows.
#include <string>
#include <vector>

#include "odyn/system/Model.h"
#include "odyn/system/Workspace.h"

namespace odyn {

struct RedundantEquation {
  std::string element;   ///< the constraint's name
  std::string kind;      ///< its kind
  std::string equation;  ///< the equation's own name (for example "spherical x")
  int row = -1;          ///< global row
};

struct DofReport {
  int movingBodies = 0;
  int coordinates = 0;    ///< 7 per body
  int velocities = 0;     ///< 6 per body
  int equations = 0;      ///< constraint equations, drivers included
  int gruebler = 0;       ///< 6 n - equations
  int rank = 0;           ///< numerical rank of Phi_q
  int dof = 0;            ///< 6 n - rank
  std::vector<RedundantEquation> redundant;
  /// A multi-line human-readable report.
  std::string str() const;
};

/// Analyses Phi_q in ws.eqs (evaluate the constraints first) and makes the independent rows
/// the active set of ws. A sparse QR in model order (linear in the model's size for chains and
/// vehicles) settles the usual case, every row independent by a clear margin; a model with
/// redundant rows, or rows near the threshold, goes on to the dense analysis that chooses them.
DofReport analyzeDof(const Model& model, Workspace& ws, double tolerance = 1e-9);

/// The same analysis, dense throughout: the reference the sparse rank is tested and
/// benchmarked against, and the chooser of redundant rows. The rank comes from a
/// column-pivoted QR of the unit rows (a row is dependent when its distance from the span of
/// the rows pivoted before it is at most tolerance), so it does not depend on the row order;
/// from each dependent group the row with the largest weight in the group's left null vector
/// is dropped, which leaves the best-conditioned set (near-ties go to the later row).
DofReport analyzeDofDense(const Model& model, Workspace& ws, double tolerance = 1e-9);

/// The rank of Phi_q (all rows, from ws.eqs) by greedy elimination in model order, from a
/// sparse Householder QR of Phi_q^T with its columns scaled to unit norm.
int constraintRank(const Model& model, const Workspace& ws, double tolerance = 1e-9);

/// Among the active rows, the equation closest to depending on the others: the one whose
/// component orthogonal to all other active rows is smallest relative to its norm (0 means
/// dependent, 1 orthogonal). Used to name the culprit when a solve turns singular.
struct WeakestEquation {
  RedundantEquation equation;
  double independence = 1.0;
};
WeakestEquation weakestActiveEquation(const Model& model, const Workspace& ws);

}  // namespace odyn
