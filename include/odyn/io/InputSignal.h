#pragma once
// InputSignal: a time history of a model's inputs from a CSV file, applied as an FMI
// importer applies them: each row's values held from its time until the next row's
// (zero-order hold), the run restarted at each row. `odyn run --inputs FILE` drives a run
// this way, so a run from the command line and an FMU stepped by an importer with the same
// signal are the same computation.
#include <string>
#include <vector>

namespace odyn {

struct InputSignal {
  std::vector<std::string> names;          ///< the inputs, in column order (after "time")
  std::vector<double> times;               ///< s, strictly increasing, the first 0
  std::vector<std::vector<double>> rows;   ///< rows[k][j]: input j from times[k] on

  /// Reads "time,name,..." (a unit in brackets after a name is allowed: "time [s]"), then
  /// rows of numbers; lines starting with '#' are comments. Throws InputError naming the
  /// file, the line and the column for anything else.
  static InputSignal readCsv(const std::string& path);
};

}  // namespace odyn
