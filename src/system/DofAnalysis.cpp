#include "odyn/system/DofAnalysis.h"

#include <sstream>

#include "odyn/system/Evaluation.h"

namespace odyn {

DofReport analyzeDof(const Model& model, Workspace& ws, double tolerance) {
  DofReport rep;
  rep.movingBodies = model.numBodies();
  rep.coordinates = model.numCoordinates();
  rep.velocities = model.numVelocities();
  rep.equations = model.numEquations();
  rep.gruebler = rep.velocities - rep.equations;

  // Greedy Gram-Schmidt over the rows in model order: a row is independent when what is
  // left of it after removing its projection on the accepted rows is not negligible
  // relative to its own norm. Two passes of orthogonalisation keep the basis orthonormal.
  const Mat J = denseConstraintJacobian(model, ws, false);
  const int n = rep.velocities, m = rep.equations;
  Mat basis(n, std::min(n, m));
  std::vector<char> keep(static_cast<std::size_t>(m), 0);
  int r = 0;
  for (int row = 0; row < m; ++row) {
    Vec x = J.row(row).transpose();
    const double norm0 = x.norm();
    if (norm0 > 0 && r > 0) {
      for (int pass = 0; pass < 2; ++pass) x -= basis.leftCols(r) * (basis.leftCols(r).transpose() * x);
    }
    if (norm0 > 0 && x.norm() > tolerance * norm0 && r < n) {
      basis.col(r++) = x / x.norm();
      keep[static_cast<std::size_t>(row)] = 1;
    } else {
      const auto [c, k] = model.rowOwner(row);
      rep.redundant.push_back({c->name(), std::string(c->kind()), c->equationName(k), row});
    }
  }
  rep.rank = r;
  rep.dof = n - r;
  ws.setActiveRows(keep);
  return rep;
}

std::string DofReport::str() const {
  std::ostringstream os;
  os << "moving bodies:        " << movingBodies << "\n"
     << "coordinates:          " << coordinates << " (velocities " << velocities << ")\n"
     << "constraint equations: " << equations << "\n"
     << "Gruebler count:       " << gruebler << "\n"
     << "rank of Phi_q:        " << rank << "\n"
     << "degrees of freedom:   " << dof << "\n"
     << "redundant equations:  " << redundant.size() << "\n";
  for (const auto& e : redundant)
    os << "  - " << e.kind << " '" << e.element << "': " << e.equation << " (row " << e.row << ")\n";
  return os.str();
}

}  // namespace odyn
