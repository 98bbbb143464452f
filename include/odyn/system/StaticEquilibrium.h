#pragma once
#include "odyn/core/Types.h"
#include "odyn/system/Model.h"
#include "odyn/system/State.h"
#include "odyn/system/Workspace.h"

namespace odyn {

struct StaticOptions {
  double tolerance = 1e-9;  ///< on the force residual, relative to the largest applied load
  int maxIterations = 100;
  /// Accept directions without restoring force (a vehicle's spins, its position and heading
  /// on the road at standstill): Newton then takes the minimum-norm step, which leaves them
  /// where they are. Otherwise such a direction is an error.
  bool allowNeutralDirections = false;
};

struct StaticResult {
  int iterations = 0;
  double residual = 0.0;  ///< max |Q - Phi_q^T lambda| / load scale at the end
  Vec lambda;             ///< multipliers of all rows (0 on redundant ones)
};

/// Static equilibrium at time state.t with v = 0: Newton on Q(q) - Phi_q^T lambda = 0,
/// Phi(q) = 0, with a finite-difference stiffness and a backtracking line search. Assembles
/// first. Throws AnalysisError when the stiffness is singular (a mechanism with a neutral
/// direction, unless allowed) or Newton does not converge.
StaticResult solveStaticEquilibrium(const Model& model, State& state, Workspace& ws,
                                    const StaticOptions& options = {});

}  // namespace odyn
