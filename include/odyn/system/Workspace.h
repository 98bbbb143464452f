#pragma once
// Workspace: every mutable array an evaluation needs, sized once per model (no allocation
// inside a step). Analyses and integrators share it.
#include <vector>

#include "odyn/core/Types.h"
#include "odyn/multibody/BodyKinematics.h"
#include "odyn/multibody/Constraint.h"

namespace odyn {

class Model;

struct Workspace {
  explicit Workspace(const Model& model);

  std::vector<BodyKinematics> kin;        ///< per body index (0 = ground)
  std::vector<ConstraintEquations> eqs;   ///< per constraint element
  Vec phi, nu, gamma;                     ///< per global constraint row
  Vec Q;                                  ///< generalized forces incl. -omega' x J' omega'
  std::vector<int> modes;                 ///< discrete states, as the integrator last set them
  /// Rows kept in solves: the independent set chosen by the DOF analysis (all by default).
  std::vector<char> activeRow;
  /// Global row -> position among active rows, or -1.
  std::vector<int> reducedRow;
  int numActive = 0;

  /// Marks every row active.
  void activateAllRows();
  /// Keeps the given rows (a mask of size numEquations).
  void setActiveRows(const std::vector<char>& mask);
};

}  // namespace odyn
