#pragma once
// The maneuver metrics a model file asks for (its `metrics:` list), evaluated on the run's
// recorded channels after the run (vehicle/ManeuverMetrics.h) and written to the summary and
// to MODEL_metrics.csv. Output only: computed from what was written, never during the run.
#include <string>
#include <vector>

#include "odyn/io/ResultTable.h"

namespace odyn {

struct ManeuverMetricSpec {
  std::string name;  ///< the maneuver's name, the first column of each metric row
  std::string type;  ///< step_response (ISO 7401) or sine_with_dwell (UN R140)
  /// step_response: input, output; sine_with_dwell: steer, yaw_rate, lateral_position.
  std::vector<std::pair<std::string, std::string>> channels;
  double steadyWindow = 1.0;  ///< s, step_response: the settled end of the record
  std::string file;           ///< where the entry is, for errors
  int line = 0, column = 0;
};

struct MetricValue {
  std::string maneuver, metric, unit;
  double value = 0;
};

/// The channel roles each type needs, in order.
std::vector<std::string> metricChannelRoles(const std::string& type);
/// The metrics of one maneuver from the recorded table. Throws std::invalid_argument when a
/// channel is missing or the record does not show the maneuver.
std::vector<MetricValue> evaluateManeuver(const ManeuverMetricSpec& spec, const ResultTable& table);
/// maneuver,metric,value,unit rows, values with round-trip precision.
void writeMetricsCsv(const std::string& path, const std::vector<MetricValue>& values);

}  // namespace odyn
