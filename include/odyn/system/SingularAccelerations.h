#pragma once
// Eq. 7 where its augmented matrix is singular or nearly so: at a singular configuration (a
// linkage through a dead-centre or change-point position, the parallel-crank chain at
// horizontal) the constraint Jacobian J loses rank for an instant, although the motion is
// smooth. The direct solve then divides by a vanishing pivot and returns accelerations that
// are rounding. Here eq. 7 is solved through its Schur complement
//   S lambda = J M^-1 Q - gamma,  S = J M^-1 J^T,   vdot = M^-1 (Q - J^T lambda),
// with S's pseudo-inverse over the eigenvalues above kRelativeCutoff of the largest: the
// accelerations satisfy every constraint direction that has not lost rank, the multipliers
// are the minimum-norm ones (bounded: the reaction along the lost direction is not
// determined by the equations, and is set to zero rather than to 1/pivot). Where no
// eigenvalue is cut this is eq. 7's exact solution, so switching to it is continuous.
#include "odyn/core/Types.h"
#include "odyn/system/Model.h"
#include "odyn/system/Workspace.h"

namespace odyn {

struct SingularSolveReport {
  int droppedDirections = 0;  ///< eigen-directions of S below the cutoff
  double residual = 0;        ///< max |J vdot - gamma| over the active rows
};

/// Relative eigenvalue cutoff of S (S's condition is that of J squared: 1e-12 drops
/// directions whose singular value fell below 1e-6 of the largest).
inline constexpr double kRelativeCutoff = 1e-12;

/// vdot (nv) and the active multipliers (ws.numActive) from ws.eqs, ws.gamma and Q.
SingularSolveReport minimumNormAccelerations(const Model& model, const Workspace& ws, const Vec& Q, Vec& vdot,
                                             Vec& lambda);

}  // namespace odyn
