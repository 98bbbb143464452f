#include "odyn/io/ResultTable.h"

#include "odyn/core/Error.h"
#include "odyn/core/InputFile.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace odyn {

std::size_t ResultTable::find(const std::string& name) const {
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return k;
  return npos;
}

ResultTable readResultCsv(const std::string& path) {
  checkInputFile(path, "results file");
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, 1, 0, "empty results file (no header)");
  ResultTable t;
  {
    std::istringstream hs(line);
    std::string cell;
    while (std::getline(hs, cell, ',')) {
      const std::size_t open = cell.find(" [");
      t.names.push_back(cell.substr(0, open));
      const std::size_t close = cell.rfind(']');
      t.units.push_back(open != std::string::npos && close != std::string::npos && close > open ? cell.substr(open + 2, close - open - 2) : "");
    }
  }
  t.columns.resize(t.names.size());
  for (int lineNo = 2; std::getline(in, line); ++lineNo) {
    if (line.empty()) continue;
    const char* p = line.c_str();
    std::size_t k = 0;
    while (true) {
      char* end = nullptr;
      const double v = std::strtod(p, &end);
      if (end == p) throw InputError(path, lineNo, static_cast<int>(p - line.c_str()) + 1, "not a number");
      if (k < t.columns.size()) t.columns[k].push_back(v);
      ++k;
      if (*end != ',') break;
      p = end + 1;
    }
    if (k != t.names.size())
      throw InputError(path, lineNo, 0, "row has " + std::to_string(k) + " values, the header " + std::to_string(t.names.size()));
  }
  return t;
}

}  // namespace odyn
