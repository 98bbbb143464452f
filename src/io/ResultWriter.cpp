#include "odyn/io/ResultWriter.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>

#include "odyn/core/Error.h"

namespace odyn {

ResultWriter::ResultWriter(const std::string& path, const Model& model) : channels_(model) {
  csv_ = std::make_unique<CsvWriter>(path, channels_.channels());
  row_.reserve(channels_.channels().size());
}

void ResultWriter::output(const State& s, DynamicSystem& sys) {
  channels_.evaluate(s, sys, row_);
  csv_->write(row_);
  if (onRow) onRow(s.t);
}

void writeRunSummary(const std::string& path, const std::string& modelName,
                     const std::string& integratorName, const IntegratorOptions& o, double tEnd,
                     double dt, const RunResult& r) {
  std::ofstream f(path);
  if (!f) throw Error("cannot open '" + path + "' for writing");
  // JSON strings: quotes, backslashes and every control character escaped.
  auto str = [](const std::string& s) {
    std::string e = "\"";
    for (char c : s) {
      if (c == '"' || c == '\\') {
        e += '\\';
        e += c;
      } else if (static_cast<unsigned char>(c) < 0x20) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
        e += buf;
      } else {
        e += c;
      }
    }
    return e + "\"";
  };
  f << std::setprecision(10);
  f << "{\n  \"model\": " << str(modelName) << ",\n  \"integrator\": " << str(integratorName)
    << ",\n  \"settings\": {\"t_end\": " << tEnd << ", \"output_interval\": " << dt << ", \"rtol\": " << o.rtol
    << ", \"atol\": " << o.atol << ", \"max_step\": " << (std::isfinite(o.maxStep) ? std::to_string(o.maxStep) : "null")
    << ", \"initial_step\": " << o.initialStep << ", \"max_wall_time\": " << o.maxWallSeconds
    << "},\n  \"completed\": " << (r.completed ? "true" : "false")
    << ",\n  \"t_reached\": " << r.t << ",\n  \"termination\": " << str(r.message)
    << ",\n  \"wall_seconds\": " << r.wallSeconds
    << ",\n  \"real_time_factor\": " << (r.wallSeconds > 0 ? r.t / r.wallSeconds : 0.0)
    << ",\n  \"statistics\": {\"steps\": " << r.stats.steps << ", \"rejected_steps\": " << r.stats.rejectedSteps
    << ", \"function_evaluations\": " << r.stats.functionEvaluations
    << ", \"jacobian_evaluations\": " << r.stats.jacobianEvaluations
    << ", \"factorizations\": " << r.stats.factorizations << ", \"repartitions\": " << r.stats.repartitions
    << ", \"events\": " << r.stats.events << ", \"singular_solves\": " << r.stats.singularSolves << "},\n  \"max_position_violation\": " << r.stats.maxPositionViolation
    << ",\n  \"max_velocity_violation\": " << r.stats.maxVelocityViolation << ",\n  \"events\": [";
  for (std::size_t i = 0; i < r.events.size(); ++i)
    f << (i ? ", " : "") << "{\"name\": " << str(r.events[i].name) << ", \"t\": " << r.events[i].t << "}";
  f << "]";
  if (!r.stepWallSeconds.empty()) {
    // The real-time figures: the deadline of a step is the fixed step itself.
    const StepTiming st = stepTiming(r.stepWallSeconds, o.fixedStep);
    f << ",\n  \"step_timing\": {\"steps\": " << st.steps << ", \"deadline_seconds\": " << o.fixedStep
      << ", \"mean_seconds\": " << st.mean << ", \"p99_seconds\": " << st.p99 << ", \"max_seconds\": " << st.max
      << ", \"over_deadline\": " << st.overDeadline << "}";
  }
  f << ",\n  \"warning_count\": " << r.warningCount << ",\n  \"warnings\": [";
  for (std::size_t i = 0; i < r.warnings.size(); ++i) f << (i ? ", " : "") << str(r.warnings[i]);
  f << "],\n  \"redundant_row_switch_count\": " << r.rowSwitchCount << ",\n  \"redundant_row_switches\": [";
  for (std::size_t i = 0; i < r.rowSwitches.size(); ++i) f << (i ? ", " : "") << str(r.rowSwitches[i]);
  f << "]\n}\n";
  f.flush();
  if (!f) throw OutputError("could not write the run summary '" + path + "' (disk full or not writable)");
}

}  // namespace odyn
