#include "odyn/io/InputSignal.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "odyn/core/Error.h"
#include "odyn/core/InputFile.h"

namespace odyn {

namespace {

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::string trimmed(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// "pedal [-]" -> "pedal"
std::string nameOf(const std::string& field) {
  const std::string f = trimmed(field);
  const auto bracket = f.find(" [");
  return bracket != std::string::npos && f.back() == ']' ? trimmed(f.substr(0, bracket)) : f;
}

}  // namespace

InputSignal InputSignal::readCsv(const std::string& path) {
  checkInputFile(path, "input signal file");
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, 0, "cannot open the input signal file");
  InputSignal sig;
  std::string line;
  int lineNo = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++lineNo;
    if (trimmed(line).empty() || trimmed(line).front() == '#') continue;
    const std::vector<std::string> fields = splitFields(line);
    if (!header) {
      if (fields.size() < 2 || nameOf(fields[0]) != "time")
        throw InputError(path, lineNo, 1, "the header must be 'time,<input>,...'");
      for (std::size_t j = 1; j < fields.size(); ++j) {
        const std::string n = nameOf(fields[j]);
        if (n.empty()) throw InputError(path, lineNo, 1, "column " + std::to_string(j + 1) + " has no name");
        if (std::find(sig.names.begin(), sig.names.end(), n) != sig.names.end())
          throw InputError(path, lineNo, 1, "input '" + n + "' has two columns");
        sig.names.push_back(n);
      }
      header = true;
      continue;
    }
    if (fields.size() != sig.names.size() + 1)
      throw InputError(path, lineNo, 1, "the row has " + std::to_string(fields.size()) + " fields, the header " +
                                            std::to_string(sig.names.size() + 1));
    std::vector<double> row;
    for (std::size_t j = 0; j < fields.size(); ++j) {
      std::size_t used = 0;
      double x = NAN;
      const std::string f = trimmed(fields[j]);
      try {
        x = std::stod(f, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (f.empty() || used != f.size() || !std::isfinite(x))
        throw InputError(path, lineNo, static_cast<int>(j + 1), "'" + f + "' is not a finite number");
      row.push_back(x);
    }
    const double t = row.front();
    if (sig.times.empty() && t != 0) throw InputError(path, lineNo, 1, "the first row must be at time 0");
    if (!sig.times.empty() && !(t > sig.times.back()))
      throw InputError(path, lineNo, 1, "times must increase (this row's time is not after the last one's)");
    sig.times.push_back(t);
    sig.rows.emplace_back(row.begin() + 1, row.end());
  }
  if (!header) throw InputError(path, 0, 0, "the input signal file is empty (no 'time,<input>,...' header)");
  if (sig.times.empty()) throw InputError(path, 0, 0, "the input signal file has a header but no rows");
  return sig;
}

}  // namespace odyn
