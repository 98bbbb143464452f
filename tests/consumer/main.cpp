// Builds against the installed headers and library only.
#include <cmath>
#include <iostream>

#include "odyn/models/ReferenceModels.h"
#include "odyn/system/KinematicAnalysis.h"
#include "odyn/version.h"

int main() {
  auto model = odyn::models::revolutePendulum();
  odyn::Workspace ws(*model);
  odyn::State s = model->initialState();
  odyn::assemblePositions(*model, s, ws);
  auto solver = odyn::makeAugmentedSolver(odyn::LinearAlgebra::Sparse);
  odyn::Vec vdot, lambda;
  odyn::solveAccelerations(*model, s, ws, *solver, vdot, lambda);
  const double expected = 9.80665 * 2.0 / 4.1;  // m g d / I_pivot
  std::cout << "odyn " << ODYN_VERSION << " consumer: alpha = " << vdot[4] << "\n";
  return std::abs(vdot[4] - expected) < 1e-12 ? 0 : 1;
}
