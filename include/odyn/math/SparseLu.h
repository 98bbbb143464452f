#pragma once
// SparseLu: the LU factorization with partial pivoting of a sparse tall matrix A (m x k,
// m >= k), left-looking after Gilbert & Peierls (1988): column j of L and U comes from a
// sparse triangular solve with the columns of L before it, over the rows a depth-first
// search of L's graph reaches from A's column; among the rows not yet pivoted, the one of
// largest magnitude becomes the pivot. The columns are taken in a fill-reducing order
// (COLAMD, computed once per pattern): P A Q = [L1; L2] U, and the k pivot rows form the
// square block B = L1 U Q^T (L1 unit lower triangular), a well-conditioned choice of k rows
// of A. Without the ordering, a chain's factors fill in quadratically.
//
// The coordinate partitioning factors A = Phi_q^T (coordinates by constraint rows): the
// pivot rows are the dependent coordinates, and B^T is their Jacobian block G_u. One pass
// costs about the nonzeros of L and U; storage only grows, so the repeated factorizations
// of one pattern do not allocate.
#include <Eigen/SparseCore>
#include <vector>

#include "odyn/core/Types.h"

namespace odyn {

using SparseMat = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

class SparseLu {
 public:
  /// Factors A (compressed) with partial pivoting. False when a column of A depends on the
  /// ones before it: its best pivot is no more than `singularRatio` times its largest entry.
  bool factor(const SparseMat& A, double singularRatio = 1e-12);
  /// The same, with the pivots taken only from the rows where allowed[row] is nonzero.
  bool factor(const SparseMat& A, double singularRatio, const std::vector<char>& allowed);
  /// Factors A with the pivot rows and column order of an earlier factor() of A's pattern
  /// (its pivotRows() and columnOrder(), kept by the caller): the block B of those rows, with
  /// new values. False when a pivot is zero or not finite.
  bool factor(const SparseMat& A, const std::vector<int>& pivotRows, const std::vector<int>& columnOrder);

  int rows() const { return m_; }
  int cols() const { return k_; }
  /// pivotRows()[j]: the row of A pivoted at step j, the j-th row of B.
  const std::vector<int>& pivotRows() const { return pivotRow_; }
  /// columnOrder()[j]: the column of A factored at step j.
  const std::vector<int>& columnOrder() const { return order_; }
  /// log |det B|; -inf when a pivot is zero.
  double logAbsDeterminant() const;
  /// b <- B^-1 b in place (b is indexed by B's rows, in pivot order, on entry; by A's
  /// columns on exit).
  void solve(Vec& b) const;
  /// b <- B^-T b in place (indexed by A's columns on entry; by B's rows on exit).
  void solveTransposed(Vec& b) const;

 private:
  bool factorColumns(const SparseMat& A, const std::vector<int>* prescribed, double singularRatio,
                     const std::vector<char>* allowed = nullptr);
  // Sizes the storage; the column order anew when A's pattern changed.
  void prepare(const SparseMat& A);
  // The rows column j of A reaches in L's graph, in topological order, into xi_[top..m).
  int reach(const SparseMat& A, int j);

  int m_ = 0, k_ = 0;
  std::vector<int> order_;              // the column of A factored at step j
  std::vector<int> outer_, inner_;      // the pattern order_ was computed for
  mutable Vec permuted_;
  // L by columns (original row indices, unit diagonal not stored), U by columns (pivot
  // indices of the rows above the diagonal) and U's diagonal.
  std::vector<int> Lp_, Li_, Up_, Ui_;
  std::vector<double> Lx_, Ux_, Udiag_;
  std::vector<int> pivotRow_, pivotOf_;  // pivotOf_[row]: its pivot index, -1 if none yet
  // Scratch of the factorization: the dense column, the reach and the search's stack.
  std::vector<double> x_;
  std::vector<int> xi_, stack_, next_, mark_;
  int stamp_ = 0;
};

}  // namespace odyn
