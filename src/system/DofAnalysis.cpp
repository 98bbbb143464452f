#include "odyn/system/DofAnalysis.h"

#include <Eigen/QR>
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

WeakestEquation weakestActiveEquation(const Model& model, const Workspace& ws) {
  const Mat J = denseConstraintJacobian(model, ws, true);  // active rows, in order
  WeakestEquation w;
  std::vector<int> globalRow;
  for (int r = 0; r < static_cast<int>(ws.activeRow.size()); ++r)
    if (ws.activeRow[static_cast<std::size_t>(r)]) globalRow.push_back(r);
  const int m = static_cast<int>(J.rows());
  if (m == 0) return w;
  // Distance of row k from the span of the others, via the QR of the others' transpose.
  for (int k = 0; k < m; ++k) {
    Mat others(J.cols(), m - 1);
    for (int i = 0, c = 0; i < m; ++i)
      if (i != k) others.col(c++) = J.row(i).transpose();
    const Vec x = J.row(k).transpose();
    Vec res = x;
    if (m > 1) {
      Eigen::ColPivHouseholderQR<Mat> qr(others);
      res = x - others * qr.solve(x);
    }
    const double ratio = x.norm() > 0 ? res.norm() / x.norm() : 0.0;
    if (ratio < w.independence) {
      w.independence = ratio;
      const auto [c, e] = model.rowOwner(globalRow[static_cast<std::size_t>(k)]);
      w.equation = {c->name(), std::string(c->kind()), c->equationName(e), globalRow[static_cast<std::size_t>(k)]};
    }
  }
  return w;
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
