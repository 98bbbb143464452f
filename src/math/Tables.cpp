#include "odyn/math/Tables.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace odyn {

std::string checkAxis(const std::vector<double>& v, const std::string& name) {
  if (v.size() < 2) return name + " axis needs at least 2 points";
  for (std::size_t k = 1; k < v.size(); ++k)
    if (!(v[k] > v[k - 1]))
      return name + " axis is not strictly increasing at point " + std::to_string(k + 1) + " (" +
             std::to_string(v[k - 1]) + " then " + std::to_string(v[k]) + ")";
  return "";
}

namespace {
// Index of the segment containing x (clamped) and the fraction along it.
// NaN gives segment 0 and a NaN fraction: the lookup returns NaN (never reads past the
// table), and the non-finite check of the element that asked names it.
std::pair<std::size_t, double> locate(const std::vector<double>& a, double x) {
  if (std::isnan(x)) return {0, x};
  if (x <= a.front()) return {0, 0.0};
  if (x >= a.back()) return {a.size() - 2, 1.0};
  const auto it = std::upper_bound(a.begin(), a.end(), x);
  const std::size_t k = static_cast<std::size_t>(it - a.begin()) - 1;
  return {k, (x - a[k]) / (a[k + 1] - a[k])};
}
}  // namespace

LinearTable::LinearTable(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)) {
  const std::string e = checkAxis(x_, "x");
  if (!e.empty()) throw std::invalid_argument(e);
  if (y_.size() != x_.size()) throw std::invalid_argument("table has " + std::to_string(x_.size()) + " abscissae but " + std::to_string(y_.size()) + " values");
}

double LinearTable::operator()(double x) const {
  const auto [k, f] = locate(x_, x);
  return y_[k] + f * (y_[k + 1] - y_[k]);
}

Table2D::Table2D(std::vector<double> x, std::vector<double> y, std::vector<std::vector<double>> z)
    : x_(std::move(x)), y_(std::move(y)), z_(std::move(z)) {
  std::string e = checkAxis(x_, "first");
  if (e.empty()) e = checkAxis(y_, "second");
  if (!e.empty()) throw std::invalid_argument(e);
  if (z_.size() != x_.size()) throw std::invalid_argument("map has " + std::to_string(z_.size()) + " rows, expected " + std::to_string(x_.size()));
  for (const auto& row : z_)
    if (row.size() != y_.size()) throw std::invalid_argument("map row has " + std::to_string(row.size()) + " values, expected " + std::to_string(y_.size()));
}

double Table2D::operator()(double x, double y) const {
  const auto [i, fx] = locate(x_, x);
  const auto [j, fy] = locate(y_, y);
  const double a = z_[i][j] + fy * (z_[i][j + 1] - z_[i][j]);
  const double b = z_[i + 1][j] + fy * (z_[i + 1][j + 1] - z_[i + 1][j]);
  return a + fx * (b - a);
}

}  // namespace odyn
