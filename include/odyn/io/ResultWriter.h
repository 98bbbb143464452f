#pragma once
// ResultWriter: an OutputSink that writes the standard channels of a model
// (system/Channels.h) to CSV as the run goes (every row flushed, so a run that fails keeps
// its rows).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "odyn/integrators/Integrator.h"
#include "odyn/io/CsvWriter.h"
#include "odyn/system/Channels.h"

namespace odyn {

class ResultWriter final : public OutputSink {
 public:
  ResultWriter(const std::string& path, const Model& model);
  void output(const State& state, DynamicSystem& system) override;
  std::size_t rows() const { return csv_->rows(); }
  const std::vector<Channel>& channels() const { return channels_.channels(); }
  /// Called with (t, fraction done) after each row, for progress displays.
  std::function<void(double)> onRow;

 private:
  ChannelSet channels_;
  std::unique_ptr<CsvWriter> csv_;
  std::vector<double> row_;
};

/// What a run's summary records so that the run can be repeated and checked.
struct RunProvenance {
  std::string commandLine;             ///< the arguments as given, joined by spaces
  std::string modelFile;               ///< the model file ("" for a built-in model)
  std::vector<std::string> overrides;  ///< the --set overrides, as given
  std::string inputsFile;              ///< the --inputs signal ("" for none)
  bool settled = false;                ///< the run started at a static equilibrium
  int settleIterations = 0;
  double settleResidual = 0;
  bool rollingStart = false;
  double initialSpeed = 0;             ///< m/s, of a rolling start
};

/// A 64-bit FNV-1a fingerprint of a file's bytes, as 16 hex digits ("" if unreadable): tells
/// whether a model file is the one a summary was made from (not a cryptographic hash).
std::string fileFingerprint(const std::string& path);

/// Writes the run summary as JSON (a JSON library's output: valid for any names; invalid
/// UTF-8 replaced): odyn's version and revision, the command line, the model file and its
/// fingerprint, the overrides, the integrator and its settings, the start (settled or
/// rolling), the statistics, wall time, largest violations, events, warnings, whether the
/// run was interrupted and why it ended (docs/summary.schema.json).
void writeRunSummary(const std::string& path, const std::string& modelName,
                     const std::string& integratorName, const IntegratorOptions& options,
                     double tEnd, double outputInterval, const RunResult& result,
                     const RunProvenance& provenance = {});

}  // namespace odyn
