#pragma once
// A results CSV read back: for tools that work on a finished run (odyn animate, odyn
// report), never during one.
#include <cstddef>
#include <string>
#include <vector>

namespace odyn {

/// Columns of a results file as odyn writes it: a header `name [unit],...`, then rows of
/// numbers.
struct ResultTable {
  std::vector<std::string> names;             ///< without the unit
  std::vector<std::string> units;             ///< "" where the header gives none
  std::vector<std::vector<double>> columns;   ///< [channel][row]
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  /// The channel's index, or npos.
  std::size_t find(const std::string& name) const;
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
};

/// Reads a results CSV. Throws InputError naming the file and the line of a bad value or a
/// row of the wrong length.
ResultTable readResultCsv(const std::string& path);

}  // namespace odyn
