#pragma once
// ResultWriter: an OutputSink that writes the standard channels of a model
// (system/Channels.h), all or those chosen by name patterns, to CSV or HDF5 as the run goes
// (rows reach the disk at least every kFlushSeconds and all of them when the writer is
// flushed or destroyed, so a run that fails keeps its rows).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "odyn/integrators/Integrator.h"
#include "odyn/io/ManeuverReport.h"
#include "odyn/io/ResultFile.h"
#include "odyn/system/Channels.h"

namespace odyn {

struct ResultOptions {
  ResultFormat format = ResultFormat::Csv;
  /// Glob patterns of the channels written (ChannelSelection.h); empty: every channel.
  std::vector<std::string> channels;
  std::string modelName;  ///< recorded in the file where the format has a place for it
};

class ResultWriter final : public OutputSink {
 public:
  /// Throws std::invalid_argument for a pattern that matches no channel, OutputError when
  /// the file cannot be created.
  ResultWriter(const std::string& path, const Model& model, const ResultOptions& options = {});
  void output(const State& state, DynamicSystem& system) override;
  /// Writes every row so far (the destructor does too).
  void flush() { file_->flush(); }
  std::size_t rows() const { return file_->rows(); }
  /// The channels written, in column order.
  const std::vector<Channel>& channels() const { return selected_; }
  /// Called with (t, fraction done) after each row, for progress displays.
  std::function<void(double)> onRow;

 private:
  ChannelSet channels_;
  std::vector<std::size_t> columns_;  // of channels_, written
  std::vector<Channel> selected_;
  std::unique_ptr<ResultFile> file_;
  std::vector<double> row_, written_;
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
  /// What the model reader found legal but probably wrong (LoadedModel::warnings).
  std::vector<std::string> modelWarnings;
  /// The maneuver metrics of the run (ManeuverReport.h), and why those not given could not
  /// be computed.
  std::vector<MetricValue> metrics;
  std::vector<std::string> metricErrors;
};

/// The model file (absolute when the one as given is not found from here), the overrides,
/// the command line and the inputs file of a summary writeRunSummary wrote. Throws
/// InputError when the file is missing or not JSON.
RunProvenance readRunProvenance(const std::string& summaryPath);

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
