#include "odyn/system/DofAnalysis.h"

#include "odyn/core/Error.h"

#include <Eigen/OrderingMethods>
#include <Eigen/QR>
#include <Eigen/SparseQR>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "odyn/system/Evaluation.h"

namespace odyn {

namespace {

// The rank of Phi_q and a basis of its rows from a column-pivoted Householder QR of
// Phi_q^T with its columns (the rows of Phi_q) scaled to unit norm: a row is dependent when
// its distance from the span of the rows chosen before it, largest distance first, is at most
// tolerance. Pivoting makes the decision independent of the row order: in model order, a row
// accepted with a small remainder (5e-6 on the settled car) amplifies the rounding of an
// exactly dependent row after it past any tolerance (1e-11 at rest, 1.3e-9 two seconds later).
// For each dependent row j, coefficients[j] holds b with u_j = sum_i b_i u_{kept[i]} (u: the
// unit rows), its group's left null vector.
struct RowBasis {
  std::vector<int> kept, dependent, zero;
  Mat coefficients;  ///< kept.size() x dependent.size()
};

RowBasis pivotedRowBasis(const Mat& J, double tolerance) {
  RowBasis b;
  std::vector<int> nonzero;
  for (int row = 0; row < J.rows(); ++row) (J.row(row).norm() > 0 ? nonzero : b.zero).push_back(row);
  const int m = static_cast<int>(nonzero.size());
  if (m == 0) return b;
  Mat U(J.cols(), m);
  for (int k = 0; k < m; ++k) U.col(k) = J.row(nonzero[static_cast<std::size_t>(k)]).transpose().normalized();
  Eigen::ColPivHouseholderQR<Mat> qr(U);
  const Mat R = qr.matrixR().topRows(std::min<Eigen::Index>(U.rows(), m)).triangularView<Eigen::Upper>();
  int r = 0;
  while (r < std::min<int>(static_cast<int>(U.rows()), m) && std::abs(R(r, r)) > tolerance) ++r;
  const auto& perm = qr.colsPermutation().indices();
  for (int k = 0; k < m; ++k) (k < r ? b.kept : b.dependent).push_back(nonzero[static_cast<std::size_t>(perm[k])]);
  // (Eigen's triangular solve with an empty side reads through a null pointer: UBSan.)
  b.coefficients = Mat::Zero(r, m - r);
  if (r > 0 && m > r) b.coefficients = R.topLeftCorner(r, r).triangularView<Eigen::Upper>().solve(R.block(0, r, r, m - r));
  return b;
}

using SparseMat = Eigen::SparseMatrix<double>;

DofReport countsOf(const Model& model) {
  DofReport rep;
  rep.movingBodies = model.numBodies();
  rep.coordinates = model.numCoordinates();
  rep.velocities = model.numVelocities();
  rep.equations = model.numEquations();
  rep.gruebler = rep.velocities - rep.equations;
  return rep;
}

void requireFinite(const Model& model, const SparseMat& J) {
  Vec bad = Vec::Zero(J.rows());
  for (int col = 0; col < J.outerSize(); ++col)
    for (SparseMat::InnerIterator it(J, col); it; ++it)
      if (!std::isfinite(it.value())) bad[it.row()] = 1;
  for (int row = 0; row < J.rows(); ++row)
    if (bad[row] != 0) {
      const auto [c, k] = model.rowOwner(row);
      throw NonFiniteError("equation '" + c->equationName(k) + "' of " + std::string(c->kind()) + " '" + c->name() +
                           "' has a non-finite Jacobian (a position or a marker far beyond any scale)");
    }
}

// A row order for the QR of Phi_q^T (rows: velocity coordinates; columns: equations in model
// order). Eigen's SparseQR makes row p the diagonal of the p-th pivot column and follows the
// elimination tree from that row's first column, so a diagonal row far from its column's
// nonzeros fills R with a long path (a chain of N bodies has 6 coordinates per body and 3 to 5
// equations per joint: the natural order drifts and costs O(N^3)). Here each column in turn
// takes one of its own coordinates not yet taken, the one whose last use comes first, as its
// diagonal; the coordinates no column took follow. A row permutation does not change the
// distances the rank is decided on (Q is orthogonal), only the fill.
Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> diagonalRowOrder(const SparseMat& Jt) {
  const int n = static_cast<int>(Jt.rows()), m = static_cast<int>(Jt.cols());
  std::vector<int> lastUse(static_cast<std::size_t>(n), -1), position(static_cast<std::size_t>(n), -1);
  for (int col = 0; col < m; ++col)
    for (SparseMat::InnerIterator it(Jt, col); it; ++it) lastUse[static_cast<std::size_t>(it.row())] = col;
  int next = 0;
  for (int col = 0; col < m; ++col) {
    int pick = -1;
    for (SparseMat::InnerIterator it(Jt, col); it; ++it) {
      const auto r = static_cast<std::size_t>(it.row());
      if (position[r] < 0 && it.value() != 0 && (pick < 0 || lastUse[r] < lastUse[static_cast<std::size_t>(pick)]))
        pick = static_cast<int>(it.row());
    }
    if (pick >= 0) position[static_cast<std::size_t>(pick)] = next++;
  }
  for (auto& p : position)
    if (p < 0) p = next++;
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> P(n);
  for (int r = 0; r < n; ++r) P.indices()[r] = position[static_cast<std::size_t>(r)];
  return P;
}

}  // namespace

namespace {

struct SparseRank {
  int rank = 0;
  double smallestPivot = 1.0;  ///< the smallest distance of an accepted row (rows of unit norm)
};

SparseRank sparseRank(const Model& model, const Workspace& ws, double tolerance) {
  // Householder QR of Phi_q^T, its columns (the rows of Phi_q scaled to unit norm) in model
  // order, no pivoting: what is left of column k after the reflectors of the columns accepted
  // before it is its distance from their span, the quantity Gram-Schmidt measures; Eigen's
  // SparseQR moves a column whose remainder is under the threshold to the end. The fill of a
  // model-order factorization stays within the bodies each row couples (a chain: banded).
  SparseMat J = sparseConstraintJacobian(model, ws, false);
  requireFinite(model, J);
  Vec scale = Vec::Zero(J.rows());
  for (int col = 0; col < J.outerSize(); ++col)
    for (SparseMat::InnerIterator it(J, col); it; ++it) scale[it.row()] += it.value() * it.value();
  for (int row = 0; row < J.rows(); ++row) scale[row] = scale[row] > 0 ? 1.0 / std::sqrt(scale[row]) : 0.0;
  const SparseMat Jt = SparseMat(scale.asDiagonal() * J).transpose();
  SparseRank out;
  if (Jt.cols() == 0) return out;
  Eigen::SparseQR<SparseMat, Eigen::NaturalOrdering<int>> qr;
  // Eigen accepts a pivot >= the threshold, Gram-Schmidt one > tolerance: never accept 0.
  qr.setPivotThreshold(std::max(tolerance, 1e-300));
  qr.compute(diagonalRowOrder(Jt) * Jt);
  if (qr.info() != Eigen::Success) throw AnalysisError("the sparse QR of the constraint Jacobian failed");
  out.rank = static_cast<int>(qr.rank());
  const SparseMat R = qr.matrixR();
  for (int k = 0; k < out.rank; ++k) out.smallestPivot = std::min(out.smallestPivot, std::abs(R.coeff(k, k)));
  return out;
}

}  // namespace

int constraintRank(const Model& model, const Workspace& ws, double tolerance) {
  return sparseRank(model, ws, tolerance).rank;
}

DofReport analyzeDof(const Model& model, Workspace& ws, double tolerance) {
  // The sparse rank settles the usual case, every row clearly independent (by 1000 times the
  // tolerance, so that rounding cannot make the two analyses disagree); redundant rows, and
  // rows near the threshold, go to the dense analysis below.
  const SparseRank sparse = sparseRank(model, ws, tolerance);
  if (sparse.rank < model.numEquations() || sparse.smallestPivot < 1e3 * tolerance)
    return analyzeDofDense(model, ws, tolerance);
  DofReport rep = countsOf(model);
  rep.rank = rep.equations;
  rep.dof = rep.velocities - rep.rank;
  ws.setActiveRows(std::vector<char>(static_cast<std::size_t>(rep.equations), 1));
  return rep;
}

DofReport analyzeDofDense(const Model& model, Workspace& ws, double tolerance) {
  DofReport rep = countsOf(model);
  const SparseMat Js = sparseConstraintJacobian(model, ws, false);
  requireFinite(model, Js);
  const Mat J(Js);
  const int m = rep.equations;
  const RowBasis basis = pivotedRowBasis(J, tolerance);
  std::vector<char> keep(static_cast<std::size_t>(m), 1);
  std::vector<int> dropped = basis.zero;
  if (!basis.dependent.empty()) {
    // Which member of a dependent group to drop is chosen from the group's left null vector
    // n (sum_i n_i u_i = 0 over the unit rows u), not from the pivot order: dropping the row
    // with the largest weight |n_i| leaves the best-conditioned set. Several groups: Gaussian
    // elimination with row pivoting on the null vectors.
    const int r = static_cast<int>(basis.kept.size()), d = static_cast<int>(basis.dependent.size());
    Mat W = Mat::Zero(m, d);
    for (int k = 0; k < d; ++k) {
      for (int i = 0; i < r; ++i) W(basis.kept[static_cast<std::size_t>(i)], k) = basis.coefficients(i, k);
      W(basis.dependent[static_cast<std::size_t>(k)], k) = -1.0;
    }
    std::vector<char> used(static_cast<std::size_t>(m), 0);
    for (int k = 0; k < d; ++k) {
      // Largest weight; among near-ties the later row, so that symmetric groups resolve as
      // in model order.
      double best = 0;
      for (int i = 0; i < m; ++i)
        if (!used[static_cast<std::size_t>(i)]) best = std::max(best, std::abs(W(i, k)));
      int piv = -1;
      for (int i = 0; i < m; ++i)
        if (!used[static_cast<std::size_t>(i)] && std::abs(W(i, k)) >= (1 - 1e-6) * best) piv = i;
      if (piv < 0) throw NonFiniteError(
            "the redundant rows could not be chosen: their null vectors are not finite (a body position or marker "
            "far beyond any physical scale?)");
      used[static_cast<std::size_t>(piv)] = 1;
      dropped.push_back(piv);
      for (int j = k + 1; j < d; ++j) W.col(j) -= (W(piv, j) / W(piv, k)) * W.col(k);
    }
  }
  std::sort(dropped.begin(), dropped.end());
  for (int row : dropped) keep[static_cast<std::size_t>(row)] = 0;
  for (int row : dropped) {
    const auto [c, k] = model.rowOwner(row);
    rep.redundant.push_back({c->name(), std::string(c->kind()), c->equationName(k), row});
  }
  rep.rank = static_cast<int>(basis.kept.size());
  rep.dof = rep.velocities - rep.rank;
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
