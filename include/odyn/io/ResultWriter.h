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

/// Writes the run summary as JSON: model, integrator, settings, statistics, wall time,
/// largest violations, termination reason and events.
void writeRunSummary(const std::string& path, const std::string& modelName,
                     const std::string& integratorName, const IntegratorOptions& options,
                     double tEnd, double outputInterval, const RunResult& result);

}  // namespace odyn
