#include "odyn/math/SparseLu.h"

#include <Eigen/OrderingMethods>
#include <algorithm>
#include <cmath>
#include <limits>

namespace odyn {

bool SparseLu::factor(const SparseMat& A, double singularRatio) { return factorColumns(A, nullptr, singularRatio); }

bool SparseLu::factor(const SparseMat& A, double singularRatio, const std::vector<char>& allowed) {
  if (static_cast<Eigen::Index>(allowed.size()) != A.rows()) return false;
  return factorColumns(A, nullptr, singularRatio, &allowed);
}

bool SparseLu::factor(const SparseMat& A, const std::vector<int>& pivotRows, const std::vector<int>& columnOrder) {
  if (static_cast<Eigen::Index>(pivotRows.size()) != A.cols() || columnOrder.size() != pivotRows.size()) return false;
  order_ = columnOrder;
  outer_.assign(A.outerIndexPtr(), A.outerIndexPtr() + A.cols() + 1);  // taken as the order's pattern
  inner_.assign(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
  return factorColumns(A, &pivotRows, 0.0);
}

void SparseLu::prepare(const SparseMat& A) {
  m_ = static_cast<int>(A.rows());
  k_ = static_cast<int>(A.cols());
  const bool samePattern = static_cast<int>(outer_.size()) == k_ + 1 && static_cast<Eigen::Index>(inner_.size()) == A.nonZeros() &&
                           std::equal(outer_.begin(), outer_.end(), A.outerIndexPtr()) &&
                           std::equal(inner_.begin(), inner_.end(), A.innerIndexPtr());
  if (!samePattern) {
    outer_.assign(A.outerIndexPtr(), A.outerIndexPtr() + k_ + 1);
    inner_.assign(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
    order_.resize(k_);
    if (k_ > 0) {
      Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> perm;
      Eigen::COLAMDOrdering<int>()(A, perm);  // indices()[c]: the step that factors column c
      for (int c = 0; c < k_; ++c) order_[perm.indices()[c]] = c;
    }
  }
  const std::size_t m = static_cast<std::size_t>(m_);
  if (x_.size() != m) {
    x_.assign(m, 0.0);
    xi_.assign(m, 0);
    stack_.assign(m, 0);
    next_.assign(m, 0);
    mark_.assign(m, 0);
    stamp_ = 0;
  }
  pivotOf_.assign(m, -1);
  Lp_.assign(1, 0);
  Up_.assign(1, 0);
  Li_.clear();
  Lx_.clear();
  Ui_.clear();
  Ux_.clear();
  Udiag_.clear();
  if (Li_.capacity() == 0) {  // a first guess at the fill; the vectors grow from there
    Li_.reserve(4 * A.nonZeros());
    Lx_.reserve(Li_.capacity());
    Ui_.reserve(Li_.capacity());
    Ux_.reserve(Li_.capacity());
  }
  Udiag_.reserve(k_);
  Lp_.reserve(k_ + 1);
  Up_.reserve(k_ + 1);
  if (permuted_.size() != k_) permuted_.resize(k_);
}

// Depth-first search from each row of A(:, j): a row pivoted at column c leads to the rows
// of L(:, c). Rows finish in post-order, written from the end of xi_, so xi_[top..m) lists
// every row before the rows its elimination updates.
int SparseLu::reach(const SparseMat& A, int j) {
  if (++stamp_ == std::numeric_limits<int>::max()) {
    std::fill(mark_.begin(), mark_.end(), 0);
    stamp_ = 1;
  }
  int top = m_;
  auto firstChild = [&](int row) { return pivotOf_[row] < 0 ? 0 : Lp_[pivotOf_[row]]; };
  auto endChild = [&](int row) { return pivotOf_[row] < 0 ? 0 : Lp_[pivotOf_[row] + 1]; };
  for (SparseMat::InnerIterator it(A, j); it; ++it) {
    const int start = static_cast<int>(it.row());
    if (mark_[start] == stamp_) continue;
    int depth = 0;
    stack_[0] = start;
    next_[0] = firstChild(start);
    mark_[start] = stamp_;
    while (depth >= 0) {
      const int row = stack_[depth];
      const int end = endChild(row);
      bool descended = false;
      while (next_[depth] < end) {
        const int child = Li_[next_[depth]++];
        if (mark_[child] == stamp_) continue;
        mark_[child] = stamp_;
        ++depth;
        stack_[depth] = child;
        next_[depth] = firstChild(child);
        descended = true;
        break;
      }
      if (!descended) {
        xi_[--top] = row;
        --depth;
      }
    }
  }
  return top;
}

bool SparseLu::factorColumns(const SparseMat& A, const std::vector<int>* prescribed, double singularRatio,
                             const std::vector<char>* allowed) {
  prepare(A);
  pivotRow_.assign(k_, -1);
  for (int j = 0; j < k_; ++j) {
    const int column = order_[j];
    double columnMax = 0;
    for (SparseMat::InnerIterator it(A, column); it; ++it) {
      x_[it.row()] = it.value();
      columnMax = std::max(columnMax, std::abs(it.value()));
    }
    const int top = reach(A, column);
    // Eliminate with the columns of L the reach passes through, in topological order.
    for (int p = top; p < m_; ++p) {
      const int row = xi_[p];
      const int c = pivotOf_[row];
      if (c < 0) continue;
      const double xr = x_[row];
      Ui_.push_back(c);
      Ux_.push_back(xr);
      for (int q = Lp_[c]; q < Lp_[c + 1]; ++q)
        x_[Li_[q]] -= Lx_[q] * xr;
    }
    int pivot = -1;
    if (prescribed) {
      pivot = (*prescribed)[j];
      if (pivot < 0 || pivot >= m_ || pivotOf_[pivot] >= 0 ||
          mark_[pivot] != stamp_)
        pivot = -1;  // not a free row this column reaches: a zero pivot
    } else {
      double best = -1;
      for (int p = top; p < m_; ++p) {
        const int row = xi_[p];
        if (pivotOf_[row] >= 0 || (allowed && !(*allowed)[row])) continue;
        const double a = std::abs(x_[row]);
        if (a > best) {
          best = a;
          pivot = row;
        }
      }
    }
    const double u = pivot >= 0 ? x_[pivot] : 0.0;
    const bool ok = std::isfinite(u) && std::abs(u) > singularRatio * columnMax && u != 0.0;
    if (ok) {
      pivotOf_[pivot] = j;
      pivotRow_[j] = pivot;
      Udiag_.push_back(u);
      for (int p = top; p < m_; ++p) {
        const int row = xi_[p];
        if (pivotOf_[row] >= 0) continue;
        Li_.push_back(row);
        Lx_.push_back(x_[row] / u);
      }
    }
    for (int p = top; p < m_; ++p) x_[xi_[p]] = 0.0;
    if (!ok) return false;
    Lp_.push_back(static_cast<int>(Li_.size()));
    Up_.push_back(static_cast<int>(Ui_.size()));
  }
  return true;
}

double SparseLu::logAbsDeterminant() const {
  double s = 0;
  for (double u : Udiag_) s += std::log(std::abs(u));
  return static_cast<int>(Udiag_.size()) == k_ ? s : -std::numeric_limits<double>::infinity();
}

// B = L1 U Q^T: forward with L1 (its entries in the rows pivoted later), back with U, then
// the steps back to A's columns.
void SparseLu::solve(Vec& b) const {
  for (int j = 0; j < k_; ++j) {
    const double bj = b[j];
    if (bj == 0.0) continue;
    for (int q = Lp_[j]; q < Lp_[j + 1]; ++q) {
      const int i = pivotOf_[Li_[q]];
      if (i >= 0) b[i] -= Lx_[q] * bj;
    }
  }
  for (int j = k_ - 1; j >= 0; --j) {
    b[j] /= Udiag_[j];
    const double xj = b[j];
    for (int q = Up_[j]; q < Up_[j + 1]; ++q)
      b[Ui_[q]] -= Ux_[q] * xj;
  }
  for (int j = 0; j < k_; ++j) permuted_[order_[j]] = b[j];
  b = permuted_;
}

// B^T = Q U^T L1^T: A's columns to steps, forward with U^T (column j of U is row j of U^T),
// then back with L1^T.
void SparseLu::solveTransposed(Vec& b) const {
  for (int j = 0; j < k_; ++j) permuted_[j] = b[order_[j]];
  b = permuted_;
  for (int j = 0; j < k_; ++j) {
    double s = b[j];
    for (int q = Up_[j]; q < Up_[j + 1]; ++q)
      s -= Ux_[q] * b[Ui_[q]];
    b[j] = s / Udiag_[j];
  }
  for (int j = k_ - 1; j >= 0; --j) {
    double s = b[j];
    for (int q = Lp_[j]; q < Lp_[j + 1]; ++q) {
      const int i = pivotOf_[Li_[q]];
      if (i >= 0) s -= Lx_[q] * b[i];
    }
    b[j] = s;
  }
}

}  // namespace odyn
