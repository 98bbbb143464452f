#pragma once
// Interpolation tables for maps (engine torque, BSFC, target speed lines).
#include <string>
#include <vector>

namespace odyn {

/// Piecewise-linear y(x), clamped to the end values outside the table.
/// Throws std::invalid_argument unless x has >= 2 strictly increasing entries.
class LinearTable {
 public:
  LinearTable() = default;
  LinearTable(std::vector<double> x, std::vector<double> y);
  double operator()(double x) const;
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }

 private:
  std::vector<double> x_, y_;
};

/// Bilinear z(x, y) on a rectangular grid, z[i][j] at (x_i, y_j), clamped outside.
/// Throws std::invalid_argument naming the axis that is not strictly increasing.
class Table2D {
 public:
  Table2D() = default;
  Table2D(std::vector<double> x, std::vector<double> y, std::vector<std::vector<double>> z);
  double operator()(double x, double y) const;
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }

 private:
  std::vector<double> x_, y_;
  std::vector<std::vector<double>> z_;
};

/// Checks that v has >= 2 strictly increasing entries; returns "" or what is wrong.
std::string checkAxis(const std::vector<double>& v, const std::string& name);

}  // namespace odyn
