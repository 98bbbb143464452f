#pragma once
// ResultWriter: an OutputSink that writes the standard channels of a model to CSV as the
// run goes (every row flushed, so a run that fails keeps its rows): per body position,
// Euler parameters, velocity, angular velocity (body frame), acceleration; per joint the
// reaction force and torque on marker I (global); the constraint violations.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "odyn/integrators/Integrator.h"
#include "odyn/io/CsvWriter.h"

namespace odyn {

class ResultWriter final : public OutputSink {
 public:
  ResultWriter(const std::string& path, const Model& model);
  void output(const State& state, DynamicSystem& system) override;
  std::size_t rows() const { return csv_->rows(); }
  const std::vector<Channel>& channels() const { return channels_; }
  /// Called with (t, fraction done) after each row, for progress displays.
  std::function<void(double)> onRow;

 private:
  const Model& model_;
  std::vector<Channel> channels_;
  std::unique_ptr<CsvWriter> csv_;
  std::vector<double> row_;
  Vec vdot_, lambda_;
};

/// Writes the run summary as JSON: model, integrator, settings, statistics, wall time,
/// largest violations, termination reason and events.
void writeRunSummary(const std::string& path, const std::string& modelName,
                     const std::string& integratorName, const IntegratorOptions& options,
                     double tEnd, double outputInterval, const RunResult& result);

}  // namespace odyn
