#include "odyn/io/ResultWriter.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "odyn/core/Error.h"
#include "odyn/core/InputFile.h"
#include "odyn/io/ChannelSelection.h"
#include "odyn/version.h"

namespace odyn {

ResultWriter::ResultWriter(const std::string& path, const Model& model, const ResultOptions& options) : channels_(model) {
  const std::vector<Channel>& all = channels_.channels();
  if (options.channels.empty())
    for (std::size_t k = 0; k < all.size(); ++k) columns_.push_back(k);
  else
    columns_ = selectChannels(all, options.channels);
  for (std::size_t k : columns_) selected_.push_back(all[k]);
  file_ = openResultFile(path, selected_, options.format, options.modelName);
  row_.reserve(all.size());
  written_.resize(columns_.size());
}

void ResultWriter::output(const State& s, DynamicSystem& sys) {
  channels_.evaluate(s, sys, row_);
  for (std::size_t k = 0; k < columns_.size(); ++k) written_[k] = row_[columns_[k]];
  file_->write(written_);
  if (onRow) onRow(s.t);
}

std::string fileFingerprint(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return "";
  std::uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a, 64 bit: offset basis and prime
  char buf[65536];
  while (f) {
    f.read(buf, sizeof buf);
    for (std::streamsize k = 0; k < f.gcount(); ++k) {
      h ^= static_cast<unsigned char>(buf[k]);
      h *= 0x100000001b3ull;
    }
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

RunProvenance readRunProvenance(const std::string& summaryPath) {
  checkInputFile(summaryPath, "run summary");
  std::ifstream in(summaryPath);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(summaryPath, 0, 0, std::string("not a valid run summary: ") + e.what());
  }
  RunProvenance p;
  const auto text = [&](const char* key) { return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string(); };
  p.modelFile = text("model_file");
  const std::string absolute = text("model_file_absolute");
  if (!p.modelFile.empty() && !std::filesystem::exists(p.modelFile) && !absolute.empty()) p.modelFile = absolute;
  if (j.contains("overrides") && j["overrides"].is_array())
    for (const auto& o : j["overrides"])
      if (o.is_string()) p.overrides.push_back(o.get<std::string>());
  p.commandLine = text("command_line");
  p.inputsFile = text("inputs_file");
  return p;
}

namespace {
// A finite number, or null (JSON has no NaN or infinity).
nlohmann::ordered_json number(double x) { return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr); }
}  // namespace

void writeRunSummary(const std::string& path, const std::string& modelName,
                     const std::string& integratorName, const IntegratorOptions& o, double tEnd,
                     double dt, const RunResult& r, const RunProvenance& p) {
  using json = nlohmann::ordered_json;  // the keys in the order written
  json j;
  j["odyn_version"] = ODYN_VERSION;
  j["git_revision"] = ODYN_GIT_REVISION;
  j["command_line"] = p.commandLine;
  j["model"] = modelName;
  j["model_file"] = p.modelFile.empty() ? json(nullptr) : json(p.modelFile);
  j["model_file_fnv1a64"] = p.modelFile.empty() ? json(nullptr) : json(fileFingerprint(p.modelFile));
  // Absolute too, so that `odyn animate` finds the model from any folder.
  j["model_file_absolute"] = p.modelFile.empty() ? json(nullptr) : json(std::filesystem::absolute(p.modelFile).lexically_normal().string());
  j["overrides"] = p.overrides;
  j["inputs_file"] = p.inputsFile.empty() ? json(nullptr) : json(p.inputsFile);
  j["integrator"] = integratorName;
  j["settings"] = {{"t_end", number(tEnd)},
                   {"output_interval", number(dt)},
                   {"rtol", number(o.rtol)},
                   {"atol", number(o.atol)},
                   {"max_step", number(o.maxStep)},
                   {"initial_step", number(o.initialStep)},
                   {"max_wall_time", number(o.maxWallSeconds)},
                   {"fixed_step", number(o.fixedStep)},
                   {"jacobian_refresh", o.fixedStepRefresh}};
  j["start"] = {{"settled", p.settled},
                {"settle_iterations", p.settleIterations},
                {"settle_residual", number(p.settleResidual)},
                {"rolling", p.rollingStart},
                {"initial_speed", number(p.initialSpeed)}};
  j["completed"] = r.completed;
  j["interrupted"] = r.message.find(kInterrupted) != std::string::npos;
  j["t_reached"] = number(r.t);
  j["termination"] = r.message;
  j["wall_seconds"] = number(r.wallSeconds);
  j["real_time_factor"] = number(r.wallSeconds > 0 ? r.t / r.wallSeconds : 0.0);
  j["statistics"] = {{"steps", r.stats.steps},
                     {"rejected_steps", r.stats.rejectedSteps},
                     {"function_evaluations", r.stats.functionEvaluations},
                     {"jacobian_evaluations", r.stats.jacobianEvaluations},
                     {"factorizations", r.stats.factorizations},
                     {"repartitions", r.stats.repartitions},
                     {"events", r.stats.events},
                     {"singular_solves", r.stats.singularSolves}};
  j["max_position_violation"] = number(r.stats.maxPositionViolation);
  j["max_velocity_violation"] = number(r.stats.maxVelocityViolation);
  j["events"] = json::array();
  for (const auto& e : r.events) j["events"].push_back({{"name", e.name}, {"t", number(e.t)}});
  if (!r.stepWallSeconds.empty()) {
    // The real-time figures: the deadline of a step is the fixed step itself.
    const StepTiming st = stepTiming(r.stepWallSeconds, o.fixedStep);
    j["step_timing"] = {{"steps", st.steps},          {"deadline_seconds", number(o.fixedStep)},
                        {"mean_seconds", number(st.mean)}, {"p99_seconds", number(st.p99)},
                        {"max_seconds", number(st.max)},   {"over_deadline", st.overDeadline}};
  }
  j["warning_count"] = r.warningCount;
  j["warnings"] = r.warnings;
  j["model_warnings"] = p.modelWarnings;
  if (!p.metrics.empty() || !p.metricErrors.empty()) {
    json metrics = json::object();
    for (const MetricValue& v : p.metrics) metrics[v.maneuver][v.metric] = {{"value", number(v.value)}, {"unit", v.unit}};
    j["maneuver_metrics"] = metrics;
    j["maneuver_metric_errors"] = p.metricErrors;
  }
  j["redundant_row_switch_count"] = r.rowSwitchCount;
  j["redundant_row_switches"] = r.rowSwitches;
  std::ofstream f(path);
  if (!f) throw OutputError("cannot open '" + path + "' for writing");
  f << j.dump(2, ' ', false, json::error_handler_t::replace) << "\n";
  f.flush();
  if (!f) throw OutputError("could not write the run summary '" + path + "' (disk full or not writable)");
}

}  // namespace odyn
