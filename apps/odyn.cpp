// odyn: the command-line front end.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "odyn/core/Error.h"
#include "odyn/core/Spelling.h"
#include "odyn/core/StopRequest.h"
#include "odyn/integrators/Scenario.h"
#include "odyn/integrators/Simulator.h"
#include "odyn/linear/FrequencyResponse.h"
#include "odyn/linear/Linearize.h"
#include "odyn/linear/Modes.h"
#include "odyn/io/CsvWriter.h"
#include "odyn/io/GltfAnimation.h"
#include "odyn/io/HtmlReport.h"
#include "odyn/io/InputSignal.h"
#include "odyn/io/LinearWriter.h"
#include "odyn/io/ModelFile.h"
#include "odyn/io/ResultWriter.h"
#include "odyn/math/Rotation.h"
#include "odyn/models/CvtPowertrain.h"
#include "odyn/models/ReferenceModels.h"
#include "odyn/elements/ElementRegistry.h"
#include "odyn/fmi/FmuExport.h"
#include "odyn/system/Evaluation.h"
#include "odyn/system/KinematicAnalysis.h"
#include "odyn/version.h"

namespace {

using namespace odyn;

// Documented exit codes (docs/reliability.md, "Exit codes of odyn").
constexpr int kExitOk = 0;
constexpr int kExitUsage = 2;
constexpr int kExitBadInput = 3;
constexpr int kExitAnalysisFailed = 4;
constexpr int kExitOutputFailed = 5;

// A command-line usage error (exit 2).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A finite number for an option, or a usage error naming the option.
double optionNumber(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  double x = 0;
  try {
    x = std::stod(text, &used);
  } catch (const std::exception&) {
    throw UsageError(option + " needs a number, got '" + text + "'");
  }
  if (used != text.size() || !std::isfinite(x)) throw UsageError(option + " needs a finite number, got '" + text + "'");
  return x;
}

// The model's name as a file name: results always go inside -o, whatever the name holds
// ('/', '..', control characters, non-ASCII bytes become '_').
std::string safeFileStem(const std::string& name) {
  std::string s;
  for (unsigned char c : name) s += (std::isalnum(c) || c == '-' || c == '_' || c == '.') ? static_cast<char>(c) : '_';
  while (!s.empty() && s.front() == '.') s.front() = '_';  // no "..", no hidden files
  if (s.empty()) s = "model";
  if (s.size() > 200) s.resize(200);
  return s;
}

const std::map<std::string, std::function<std::unique_ptr<Model>()>>& builtins() {
  static const std::map<std::string, std::function<std::unique_ptr<Model>()>> b = {
      {"slider-crank", [] { return models::drivenSliderCrank(); }},
      {"andrews", [] { return models::andrewsMechanism(); }},
      {"pendulum", [] { return models::revolutePendulum(); }},
      {"four-bar", [] { return models::parallelFourBar(); }},
      {"haug-slider-crank", [] { return models::haugSliderCrank(); }},
      {"simple-pendulum", [] { return models::simplePendulum(1.0); }},
      {"cvt-powertrain", [] { return models::cvtPowertrain(); }},
  };
  return b;
}

// A model from a file (a path ending in .yaml or .yml, or an existing file) or built in.
LoadedModel loadAny(const std::string& name, const std::vector<ParameterOverride>& overrides) {
  const bool file = name.ends_with(".yaml") || name.ends_with(".yml") || std::filesystem::is_regular_file(name);
  if (file) return loadModelFile(name, overrides);
  if (!overrides.empty()) throw Error("--set applies to model files, not to the built-in model '" + name + "'");
  auto it = builtins().find(name);
  if (it == builtins().end()) {
    std::string list;
    for (const auto& [k, v] : builtins()) list += " " + k;
    throw Error("unknown model '" + name + "': not a file, and not a built-in model (" + list.substr(1) + ")");
  }
  LoadedModel lm;
  lm.name = name;
  lm.model = it->second();
  return lm;
}

void usage(std::ostream& os) {
  os << "usage: odyn <command> [options]\n\n"
        "commands:\n"
        "  check MODEL                 assemble MODEL and report its degrees of freedom\n"
        "  info MODEL                  the elements, their states and the output channels\n"
        "  info --schema [KIND]        the model-file element kinds, or one kind's keys with\n"
        "                              units and defaults\n"
        "  run MODEL -o DIR            dynamic simulation; writes DIR/MODEL.csv and\n"
        "                              DIR/MODEL_summary.json\n"
        "      --integrator pece|ida|ida-dense|fixed   (pece)\n"
        "      --fixed-step H  the fixed-step real-time integrator with steps of H s (1e-3);\n"
        "                      the summary gives the wall time per step\n"
        "      --jacobian-refresh N   fixed step: the Jacobian refreshed over N steps (10)\n"
        "      --t-end T (1)  --dt DT output interval (0.01)  --rtol R  --atol A (the file's, else 1e-9 pece, 1e-10 ida)\n"
        "      --max-step H  --initial-step H0 (s)  --max-wall-time S (stop after S s of wall time)\n"
        "      --quiet        no progress display\n"
        "      --inputs FILE.csv   the model's inputs over time (time,name,...), each row held\n"
        "                          until the next, the run restarted there (as an FMU is stepped)\n"
        "      --settle | --no-settle   static equilibrium first (model file: simulation.settle)\n"
        "      --format csv|hdf5   the results file (csv; hdf5: one dataset per channel)\n"
        "      --channels P,...    only the channels matching these globs (time always)\n"
        "      --animation F.glb   the bodies' motion as a glTF 2.0 animation (docs/results.md)\n"
        "  animate RESULTS.csv -o F.glb   the animation of a run's results (the model its summary\n"
        "                              names, with its overrides)  [--model FILE]\n"
        "  report DIR                  DIR/report.html: each run's summary, plots and animation, one\n"
        "                              self-contained page  [-o F.html] [--channels P,...] [--no-animation]\n"
        "  export-fmu MODEL -o F.fmu   an FMI 2.0 co-simulation FMU of MODEL (docs/hil.md): its\n"
        "                              inputs, every result channel as an output, its parameters\n"
        "      --integrator pece|ida|ida-dense|fixed  --rtol R  --atol A  --fixed-step H (the file's)\n"
        "      --fmu-binary PATH       the FMU binary to pack (odyn_fmu2.so beside odyn)\n"
        "  linearize MODEL -o DIR      A, B, C, D in the independent coordinates, the modes and the\n"
        "                              frequency responses (docs/linear.md)\n"
        "      --settle | --no-settle   at the static equilibrium (the file's simulation.settle)\n"
        "      --at T         at time T of a run from the start  --speed V  rolling start (m/s)\n"
        "      --integrator I  --rtol R  --atol A   of that run\n"
        "      --inputs a,b   model inputs for B, D (all)  --outputs c,d  result channels for C, D\n"
        "      --step H       central-difference step relative to max(1, |value|) (1e-5)\n"
        "      --bode FMIN,FMAX,N   frequency grid of bode.csv in Hz (0.1,100,200)\n"
        "  study STUDY.yaml -o DIR     a parameter study on Dask (the Python package: pip install .;\n"
        "                              python -m odyn study; docs/python.md)  [--workers N]\n"
        "  kinematics MODEL -o DIR     kinematic analysis over time of a fully driven MODEL: poses,\n"
        "                              velocities, accelerations and the reactions that drive them\n"
        "      --t-end T (1)  --dt DT (0.01)  --format  --channels  --animation (as for run)\n"
        "  COMMAND --help              one command's options\n"
        "  --version                   print the version\n"
        "  --help                      this text\n\n"
        "MODEL is a YAML model file (docs/model-format.md) or a built-in model; with a file,\n"
        "  --set element.key=value  overrides a parameter (repeatable; simulation.t_end=2 too)\n"
        "built-in models:";
  for (const auto& [k, v] : builtins()) os << " " << k;
  os << "\nexit codes: 0 success, 2 usage error, 3 bad model input, 4 analysis failed, 5 results could not be written\n";
}

// The FMU binary beside the executable (build tree), else in the installed library folder.
std::string defaultFmuBinary() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  const std::filesystem::path beside = exe.parent_path() / "odyn_fmu2.so";
  if (std::filesystem::exists(beside)) return beside.string();
  return (exe.parent_path().parent_path() / ODYN_INSTALLED_FMU_BINARY).string();
}

// What a command that loads a model is given: the model and the --set overrides.
struct ModelArgs {
  std::string model;
  std::vector<std::string> sets;  ///< as given
  std::vector<ParameterOverride> overrides() const {
    std::vector<ParameterOverride> out;
    for (const std::string& text : sets) {
      try {
        out.push_back(ParameterOverride::parse(text));
      } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--set: ") + e.what());
      }
    }
    return out;
  }
};

struct ExportArgs {
  ModelArgs m;
  std::string out, binary = defaultFmuBinary();
  std::string integrator;
  std::optional<double> rtol, atol, fixedStep;
};

int exportFmuCommand(const ExportArgs& a) {
  FmuExportOptions o;
  o.overrides = a.m.overrides();
  o.binary = a.binary;
  o.integrator = a.fixedStep ? "fixed" : a.integrator;
  o.rtol = a.rtol.value_or(o.rtol);
  o.atol = a.atol.value_or(o.atol);
  o.fixedStep = a.fixedStep.value_or(o.fixedStep);
  const auto& known = integratorNames();
  if (!o.integrator.empty() && std::find(known.begin(), known.end(), o.integrator) == known.end())
    throw UsageError("--integrator must be pece, ida, ida-dense or fixed, got '" + o.integrator + "'");
  if (o.rtol < 0 || o.atol < 0 || o.fixedStep < 0) throw UsageError("--rtol, --atol and --fixed-step must be > 0");
  const FmuExportReport r = exportFmu(a.m.model, a.out, o);
  int counts[3] = {0, 0, 0};
  for (const FmuVariable& v : r.manifest.variables) ++counts[static_cast<int>(v.kind)];
  std::cout << "wrote " << a.out << " (FMI 2.0 co-simulation, model identifier " << r.manifest.modelIdentifier << ")\n"
            << "  " << counts[0] << " inputs, " << counts[1] << " outputs, " << counts[2] << " parameters; integrator "
            << r.manifest.integrator << "\n  resources:";
  for (const std::string& f : r.resources) std::cout << " " << f;
  std::cout << "\n";
  return kExitOk;
}

int check(const std::string& name, const std::vector<ParameterOverride>& overrides) {
  LoadedModel lm = loadAny(name, overrides);
  for (const std::string& w : lm.warnings) std::cout << "warning: " << w << "\n";
  auto& model = lm.model;
  Workspace ws(*model);
  State s = model->initialState();
  const AssemblyResult r = assemblePositions(*model, s, ws);
  std::cout << "model: " << name << "\n"
            << "assembled in " << r.iterations << " iterations, max |Phi| = " << r.residual << "\n"
            << r.dof.str();
  if (const std::string w = assemblyWarning(r); !w.empty()) std::cout << "warning: " << w << "\n";
  return kExitOk;
}

// The registered element kinds, or one kind's schema (a kind may exist in several sections).
int schema(const std::string& kind) {
  const ElementRegistry& registry = ElementRegistry::builtin();
  if (kind.empty()) {
    for (const char* section : {"joints", "drivers", "forces", "sensors", "powertrain"})
      std::cout << section << ": " << registry.kindList(section) << "\n";
    return 0;
  }
  bool found = false;
  for (const ElementKind* k : registry.all())
    if (k->kind == kind) {
      std::cout << ElementRegistry::describe(*k);
      found = true;
    }
  if (!found) {
    std::vector<std::string> kinds;
    for (const ElementKind* k : registry.all()) kinds.push_back(k->kind);
    throw UsageError("no element kind '" + kind + "'" + didYouMean(kind, kinds) + " (odyn info --schema lists them)");
  }
  return 0;
}

int info(const std::string& name, const std::vector<ParameterOverride>& overrides) {
  LoadedModel lm = loadAny(name, overrides);
  const Model& m = *lm.model;
  std::cout << "model: " << lm.name << "\n" << m.numBodies() << " moving bodies, " << m.constraints().size()
            << " constraints (" << m.numEquations() << " equations), " << m.forces().size() << " forces, "
            << m.sensors().size() << " sensors, " << m.powertrain().size() << " powertrain elements (" << m.numPowertrainStates() << " states)\n";
  for (const auto& b : m.bodies()) {
    if (b->isGround()) continue;
    std::cout << "  body '" << b->name() << "': mass " << b->mass() << " kg, inertia diag " << b->inertia().diagonal().transpose()
              << " kg m^2, " << b->markers().size() << " markers\n";
  }
  for (const auto& c : m.constraints())
    std::cout << "  " << c->kind() << " '" << c->name() << "': " << c->connection() << "\n";
  for (const auto& f : m.forces()) std::cout << "  " << f->kind() << " '" << f->name() << "'\n";
  for (const auto& x : m.sensors()) std::cout << "  " << x->kind() << " '" << x->name() << "'\n";
  for (const auto& e : m.powertrain()) {
    std::cout << "  " << e->kind() << " '" << e->name() << "':";
    for (int k = 0; k < e->numStates(); ++k) std::cout << " " << e->stateName(k) << " [" << e->stateUnit(k) << "]";
    std::cout << "\n";
  }
  std::cout << "output channels:\n";
  ResultWriter writer("/dev/null", m);
  for (const auto& c : writer.channels()) std::cout << "  " << c.name << " [" << c.unit << "]\n";
  std::cout << "simulation: " << lm.simulation.integrator << ", t_end " << lm.simulation.tEnd << " s, output every "
            << lm.simulation.outputInterval << " s, rtol "
            << (lm.simulation.rtol > 0 ? lm.simulation.rtol : defaultTolerance(lm.simulation.integrator)) << ", atol "
            << (lm.simulation.atol > 0 ? lm.simulation.atol : defaultTolerance(lm.simulation.integrator)) << "\n";
  return kExitOk;
}

// Passes rows on, but the first one of a later segment: it repeats the last of the one
// before (same state, same time).
class SegmentSink final : public OutputSink {
 public:
  explicit SegmentSink(OutputSink& out) : out_(out) {}
  void output(const State& s, DynamicSystem& sys) override {
    if (skipAt_ == s.t) {
      skipAt_ = NAN;
      return;
    }
    out_.output(s, sys);
  }
  void skipNextRowAt(double t) { skipAt_ = t; }

 private:
  OutputSink& out_;
  double skipAt_ = NAN;
};

// A run driven by an input signal: one integrator run per row, the row's values held.
RunResult runWithSignal(Integrator& integ, DynamicSystem& sys, State& s, double tEnd, double dt, OutputSink& writer,
                        const InputSignal& sig, const LoadedModel::Inputs& inputs) {
  SegmentSink sink(writer);
  RunResult total;
  for (std::size_t k = 0; k < sig.times.size(); ++k) {
    for (std::size_t j = 0; j < sig.names.size(); ++j) inputs.at(sig.names[j])->set(sig.rows[k][j]);
    const double until = k + 1 < sig.times.size() ? std::min(tEnd, sig.times[k + 1]) : tEnd;
    const RunResult r = integ.run(sys, s, until, dt, &sink, {});
    if (k == 0) total = r;
    else total.append(r);
    if (!r.completed || until >= tEnd) break;
    sink.skipNextRowAt(s.t);
  }
  return total;
}

// Every input of the signal must be one the model declares.
void checkSignal(const InputSignal& sig, const std::string& path, const LoadedModel::Inputs& inputs) {
  std::string known;
  for (const auto& entry : inputs) known += (known.empty() ? "" : ", ") + entry.first;
  for (const std::string& n : sig.names)
    if (!inputs.count(n))
      throw InputError(path, 0, 0, "input '" + n + "' is not an input of the model (its inputs: " +
                                       (known.empty() ? "none; declare one with {input: name}" : known) + ")");
}

// SIGINT and SIGTERM stop the run at its next step: the rows written stay, the summary is
// written and says so, and the exit code is 128 + the signal's number.
extern "C" void onStopSignal(int sig) { requestStop(sig); }

// Progress for a terminal (one line, rewritten) or a log (a line every 10 % or 30 s).
std::function<void(double)> progressDisplay(double tEnd, std::chrono::steady_clock::time_point wall0, bool tty) {
  auto last = std::make_shared<std::pair<double, double>>(-1.0, 0.0);  // fraction and wall of the last line
  return [=](double t) {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const double frac = tEnd > 0 ? t / tEnd : 1.0;
    const double left = frac > 0 ? wall * (1 - frac) / frac : 0.0;
    if (tty) {
      std::fprintf(stderr, "\r  t = %9.4f s  [%5.1f%%]  real-time factor %8.2f  %6.1f s left ", t, 100 * frac,
                   wall > 0 ? t / wall : 0.0, left);
      return;
    }
    if (frac < last->first + 0.1 && wall < last->second + 30.0 && frac < 1.0) return;
    *last = {frac, wall};
    std::fprintf(stderr, "  t = %.4f s [%.0f%%], real-time factor %.2f, %.1f s left\n", t, 100 * frac,
                 wall > 0 ? t / wall : 0.0, left);
  };
}

// Each row to the results and, when asked, to the animation's pose history.
class RowFanOut final : public OutputSink {
 public:
  RowFanOut(OutputSink& results, OutputSink* poses) : results_(results), poses_(poses) {}
  void output(const State& s, DynamicSystem& sys) override {
    results_.output(s, sys);
    if (poses_) poses_->output(s, sys);
  }

 private:
  OutputSink& results_;
  OutputSink* poses_;
};

std::string generatorName() { return std::string("odyn ") + ODYN_VERSION; }

// The animation of the rows written, also after a failed or interrupted run.
void writeAnimation(const std::string& path, const Model& model, const PoseRecorder& poses) {
  if (poses.history().frames() == 0) {
    std::cout << "  no animation: no rows were written\n";
    return;
  }
  writeGltfAnimation(path, model, poses.history(), generatorName());
  std::cout << "  animation (" << poses.history().frames() << " frames) in " << path << "\n";
}

// The model file's maneuvers need their channels written, to the CSV the metrics are read
// from: checked before the run, so that a run is never spent on metrics it cannot give.
void checkMetricChannels(const std::vector<ManeuverMetricSpec>& metrics, const ResultWriter& writer, ResultFormat format) {
  for (const ManeuverMetricSpec& m : metrics) {
    if (format != ResultFormat::Csv)
      throw InputError(m.file, m.line, m.column, "metrics '" + m.name + "': maneuver metrics are read from the CSV results (--format csv; --no-metrics skips them)");
    for (const auto& roleAndChannel : m.channels) {
      const std::string& role = roleAndChannel.first;
      const std::string& channel = roleAndChannel.second;  // a plain name: clang 14 cannot capture a binding
      const auto& cs = writer.channels();
      if (std::none_of(cs.begin(), cs.end(), [&](const Channel& c) { return c.name == channel; }))
        throw InputError(m.file, m.line, m.column, "metrics '" + m.name + "': " + role + " channel '" + channel +
                                                       "' is not written (not a channel of the model, or left out by --channels; --no-metrics skips the metrics)");
    }
  }
}

// The maneuvers' metrics from the finished run's CSV, into the summary and DIR/MODEL_metrics.csv;
// false when one could not be computed (said on stderr and in the summary).
bool reportMetrics(const std::vector<ManeuverMetricSpec>& metrics, const std::string& csvPath, const RunResult& r,
                   const std::string& metricsPath, RunProvenance& provenance) {
  if (metrics.empty()) return true;
  if (!r.completed) {
    provenance.metricErrors.push_back("maneuver metrics not computed: the run did not complete");
  } else {
    ResultTable table;
    try {
      table = readResultCsv(csvPath);
    } catch (const InputError& e) {
      provenance.metricErrors.push_back(std::string("maneuver metrics not computed: ") + e.what());
    }
    for (const ManeuverMetricSpec& m : metrics) {
      if (table.rows() == 0) break;
      try {
        const std::vector<MetricValue> v = evaluateManeuver(m, table);
        provenance.metrics.insert(provenance.metrics.end(), v.begin(), v.end());
      } catch (const std::invalid_argument& e) {
        provenance.metricErrors.push_back("metrics '" + m.name + "' (" + m.type + "): " + e.what());
      }
    }
    writeMetricsCsv(metricsPath, provenance.metrics);
    std::cout << "  metrics (" << provenance.metrics.size() << ") in " << metricsPath << "\n";
  }
  for (const std::string& e : provenance.metricErrors) std::cerr << "odyn: " << e << "\n";
  return provenance.metricErrors.empty();
}

int run(const std::string& name, const std::string& outDir, const std::string& integrator, double tEnd,
        double dt, const IntegratorOptions& opt, bool quiet, bool settle, double initialSpeed,
        std::unique_ptr<Model> model, RunProvenance provenance, const InputSignal* signal = nullptr,
        const LoadedModel::Inputs& inputs = {}, const std::string& animationPath = "", ResultOptions results = {},
        const std::vector<ManeuverMetricSpec>& metrics = {}) {
  results.modelName = name;
  std::filesystem::create_directories(outDir);
  const std::unique_ptr<Integrator> integ = makeIntegrator(integrator, opt);
  DynamicSystem sys(*model, LinearAlgebra::Sparse);
  State s = model->initialState();
  const StartReport start = prepareStart(*model, s, StartOptions{settle, initialSpeed});
  if (start.settled)
    std::cout << "settled: static equilibrium in " << start.equilibrium.iterations << " iterations, relative force residual "
              << start.equilibrium.residual << "\n";
  if (start.rolling) std::cout << "rolling start at " << initialSpeed << " m/s\n";
  const std::string stem = safeFileStem(name);
  const std::string csvPath = outDir + "/" + stem + resultExtension(results.format);
  std::unique_ptr<ResultWriter> writerOwner;
  try {
    writerOwner = std::make_unique<ResultWriter>(csvPath, *model, results);
  } catch (const std::invalid_argument& e) {  // a --channels pattern that matches nothing
    throw UsageError(e.what());
  }
  ResultWriter& writer = *writerOwner;
  checkMetricChannels(metrics, writer, results.format);
  const bool tty = !quiet && isatty(2);
  if (!quiet) writer.onRow = progressDisplay(tEnd, std::chrono::steady_clock::now(), tty);
  provenance.settled = start.settled;
  provenance.settleIterations = start.settled ? start.equilibrium.iterations : 0;
  provenance.settleResidual = start.settled ? start.equilibrium.residual : 0.0;
  provenance.rollingStart = start.rolling;
  provenance.initialSpeed = start.rolling ? initialSpeed : 0.0;
  PoseRecorder poses(*model);
  RowFanOut rows(writer, animationPath.empty() ? nullptr : &poses);
  clearStopRequest();
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
  const RunResult r =
      signal ? runWithSignal(*integ, sys, s, tEnd, dt, rows, *signal, inputs) : integ->run(sys, s, tEnd, dt, &rows, {});
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (tty) std::fprintf(stderr, "\n");
  const std::string summary = outDir + "/" + stem + "_summary.json";
  writer.flush();
  const bool metricsOk = reportMetrics(metrics, csvPath, r, outDir + "/" + stem + "_metrics.csv", provenance);
  writeRunSummary(summary, name, integ->name() + (integrator == "ida-dense" ? " (dense)" : ""), opt, tEnd, dt, r, provenance);
  std::cout << (r.completed ? "completed" : "FAILED") << ": " << r.message << "\n"
            << "  " << writer.rows() << " rows in " << csvPath << "\n  summary in " << summary << "\n"
            << "  events " << r.events.size() << ", steps " << r.stats.steps << ", evaluations " << r.stats.functionEvaluations << ", wall "
            << r.wallSeconds << " s, max |Phi| " << r.stats.maxPositionViolation << "\n";
  if (r.stats.singularSolves > 0)
    std::cout << "  " << r.stats.singularSolves << " accelerations solved at a singular configuration (minimum norm)\n";
  if (!r.stepWallSeconds.empty()) {
    const StepTiming st = stepTiming(r.stepWallSeconds, opt.fixedStep);
    std::cout << "  real time: " << st.steps << " steps of " << opt.fixedStep * 1e3 << " ms, wall per step mean "
              << st.mean * 1e6 << " us, 99th percentile " << st.p99 * 1e6 << " us, max " << st.max * 1e6 << " us; "
              << st.overDeadline << " over the " << opt.fixedStep * 1e3 << " ms deadline\n";
  }
  writer.flush();
  if (!animationPath.empty()) writeAnimation(animationPath, *model, poses);
  for (const std::string& w : r.warnings) std::cout << "  warning: " << w << "\n";
  if (r.warningCount > static_cast<long>(r.warnings.size()))
    std::cout << "  (" << r.warningCount - static_cast<long>(r.warnings.size()) << " more warnings)\n";
  if (stopRequested()) return 128 + (stopSignal() > 0 ? stopSignal() : SIGTERM);
  return r.completed && metricsOk ? kExitOk : kExitAnalysisFailed;
}


ResultFormat resultFormatOption(const std::string& text) {
  try {
    return parseResultFormat(text);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--format: ") + e.what());
  }
}

// Splits "a,b,c" (empty: none).
std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::size_t from = 0;
  while (from <= text.size() && !text.empty()) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    if (comma > from) out.push_back(text.substr(from, comma - from));
    from = comma + 1;
  }
  return out;
}

struct LinearizeRequest {
  std::string out = "out";
  double at = -1;  // < 0: at the start
  std::string integrator;
  IntegratorOptions integration;
  StartOptions start;
  LinearizationOptions linear;
  double fMin = 0.1, fMax = 100;
  int points = 200;
};

struct LinearizeArgs {
  ModelArgs m;
  std::string out = "out", integrator, inputs, outputs, bode;
  std::optional<double> at, speed, rtol, atol, step;
  std::optional<bool> settle;
};

LinearizeRequest linearizeRequest(const LinearizeArgs& a, const LoadedModel& lm) {
  LinearizeRequest r;
  r.out = a.out;
  r.at = a.at.value_or(-1);
  r.integrator = a.integrator.empty() ? lm.simulation.integrator : a.integrator;
  r.integration.rtol = a.rtol.value_or(lm.simulation.rtol);
  r.integration.atol = a.atol.value_or(lm.simulation.atol);
  r.start = StartOptions{a.settle.value_or(lm.simulation.settle), a.speed.value_or(lm.simulation.initialSpeed)};
  if (!a.inputs.empty()) r.linear.inputs = splitList(a.inputs);
  if (!a.outputs.empty()) r.linear.outputs = splitList(a.outputs);
  r.linear.relativeStep = a.step.value_or(r.linear.relativeStep);
  if (!a.bode.empty()) {
    const std::vector<std::string> grid = splitList(a.bode);
    if (grid.size() != 3) throw UsageError("--bode needs FMIN,FMAX,N");
    r.fMin = optionNumber("--bode", grid[0]), r.fMax = optionNumber("--bode", grid[1]);
    const double n = optionNumber("--bode", grid[2]);
    if (!(r.fMin > 0 && r.fMax > r.fMin && n >= 2 && n <= 1e5 && n == std::floor(n)))
      throw UsageError("--bode needs 0 < FMIN < FMAX and a whole N from 2 to 1e5");
    r.points = static_cast<int>(n);
  }
  if (!(r.linear.relativeStep > 0 && r.linear.relativeStep < 0.1)) throw UsageError("--step must be in (0, 0.1)");
  if (!(r.integration.rtol >= 0) || !(r.integration.atol >= 0)) throw UsageError("--rtol and --atol must be > 0");
  return r;
}

// The operating point: the start (settled, rolling as asked), or time T of a run from it.
State operatingPoint(const LoadedModel& lm, const LinearizeRequest& r) {
  if (r.at < 0) {
    State s = lm.model->initialState();
    const StartReport start = prepareStart(*lm.model, s, r.start);
    if (start.settled)
      std::cout << "at the static equilibrium (" << start.equilibrium.iterations << " iterations, relative force residual "
                << start.equilibrium.residual << ")\n";
    return s;
  }
  SimulatorOptions so;
  so.integrator = r.integrator;
  so.integration = r.integration;
  so.start = r.start;
  Simulator sim(*lm.model, lm.inputs, so);
  sim.doStep(r.at);
  std::cout << "at t = " << sim.time() << " s of a run (" << sim.statistics().steps << " steps)\n";
  return sim.state();
}

int linearizeCommand(const LinearizeArgs& a) {
  LoadedModel lm = loadAny(a.m.model, a.m.overrides());
  const LinearizeRequest r = linearizeRequest(a, lm);
  const State op = operatingPoint(lm, r);
  const LinearModel lin = linearize(*lm.model, op, lm.inputs, r.linear);
  const std::vector<Mode> modes = modalAnalysis(lin);
  std::filesystem::create_directories(r.out);
  writeLinearModel(r.out, lin);
  writeModes(r.out, lin, modes);
  const bool bode = lin.numInputs() > 0 && lin.numOutputs() > 0;
  if (bode) writeFrequencyResponse(r.out + "/bode.csv", lin, logFrequencies(r.fMin, r.fMax, r.points));
  std::cout << lin.numStates() << " states: " << lin.mechanismDof << " mechanism DOF (coordinates and rates), "
            << lin.powertrainStates << " powertrain states; " << lin.numInputs() << " inputs, " << lin.numOutputs()
            << " outputs\n  " << lin.method << "\n";
  if (!lin.droppedStates.empty()) {
    std::cout << "  left out, nothing depends on them:";
    for (const std::string& n : lin.droppedStates) std::cout << " " << n;
    std::cout << "\n";
  }
  std::cout << "  modes (natural frequency, damping ratio, dominant coordinates):\n";
  for (std::size_t k = 0; k < modes.size() && k < 40; ++k) {
    const Mode& m = modes[k];
    std::printf("  %3zu  %10.4f Hz  zeta %8.4f  %s%s\n", k + 1, m.naturalFrequencyHz, m.dampingRatio,
                m.neutral ? "(neutral) " : m.oscillatory ? "" : "(real) ", m.dominant().c_str());
  }
  if (modes.size() > 40) std::cout << "  ... " << modes.size() - 40 << " more in modes.csv\n";
  std::cout << "wrote A.csv B.csv C.csv D.csv states.csv linear.mat modes.csv mode_shapes.csv" << (bode ? " bode.csv" : "")
            << " to " << r.out << "\n";
  return kExitOk;
}

struct KinematicsArgs {
  ModelArgs m;
  std::string out = "out", animation, format = "csv", channels;
  std::optional<double> tEnd, dt;
};

// Kinematic analysis of a fully driven model: at each output time the pose (assembly), the
// velocities and, with eq. 7, the accelerations and the reactions that make that motion (the
// inverse dynamics), written as the standard channels in the run's formats.
int kinematics(const KinematicsArgs& a) {
  const std::string& out = a.out;
  const std::string& animationPath = a.animation;
  const double tEnd = a.tEnd.value_or(1.0), dt = a.dt.value_or(0.01);
  ResultOptions results;
  results.format = resultFormatOption(a.format);
  results.channels = splitList(a.channels);
  if (!(dt > 0) || !(tEnd >= 0) || tEnd / dt > 1e8) throw UsageError("--dt must be > 0, --t-end >= 0, at most 1e8 rows");
  LoadedModel lm = loadAny(a.m.model, a.m.overrides());
  Model& model = *lm.model;
  Workspace ws(model);
  State s = model.initialState();
  const AssemblyResult r = assemblePositions(model, s, ws);
  if (r.dof.dof != 0)
    throw AnalysisError("kinematic analysis needs a fully driven model; '" + lm.name + "' has " + std::to_string(r.dof.dof) +
                        " degrees of freedom (odyn check lists them)");
  std::filesystem::create_directories(out);
  const std::string path = out + "/" + safeFileStem(lm.name) + "_kinematics" + resultExtension(results.format);
  results.modelName = lm.name;
  std::unique_ptr<ResultWriter> writer;
  try {
    writer = std::make_unique<ResultWriter>(path, model, results);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  PoseRecorder poses(model);
  DynamicSystem sys(model, LinearAlgebra::Sparse);
  const auto start = std::chrono::steady_clock::now();
  const long steps = std::lround(tEnd / dt);
  for (long k = 0; k <= steps; ++k) {
    s.t = static_cast<double>(k) * dt;
    assemblePositions(model, s, ws);  // throws, naming the equation, where the drive cannot be followed
    solveVelocities(model, s, ws);
    writer->output(s, sys);
    poses.output(s, sys);
  }
  writer->flush();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "wrote " << writer->rows() << " rows to " << path << " in " << wall << " s\n";
  if (!animationPath.empty()) writeAnimation(animationPath, model, poses);
  return kExitOk;
}

// `odyn animate RESULTS.csv -o F.glb`: the model is the one the run's summary names (with
// its overrides), unless --model gives it.
struct AnimateArgs {
  std::string results, out, model;
  std::vector<std::string> sets;
};

int animateCommand(const AnimateArgs& a) {
  std::string modelPath = a.model;
  std::vector<ParameterOverride> overrides = ModelArgs{"", a.sets}.overrides();
  const std::string& csv = a.results;
  const std::string& out = a.out;
  if (modelPath.empty()) {
    std::filesystem::path summary = csv;
    summary.replace_extension();
    summary += "_summary.json";
    const RunProvenance p = readRunProvenance(summary.string());
    if (p.modelFile.empty())
      throw UsageError("the summary " + summary.string() + " names no model file (a built-in model): give --model FILE");
    modelPath = p.modelFile;
    if (overrides.empty())
      for (const std::string& o : p.overrides) overrides.push_back(ParameterOverride::parse(o));
  }
  const LoadedModel lm = loadAny(modelPath, overrides);
  const PoseHistory h = readPoseHistory(csv, *lm.model);
  writeGltfAnimation(out, *lm.model, h, generatorName());
  std::cout << "wrote " << out << ": " << h.frames() << " frames of " << lm.model->numBodies() << " bodies from " << csv
            << " (model " << modelPath << ")\n";
  return kExitOk;
}

// The animation of one run for its report: the model its summary names (file, else a
// built-in model's name from the command line), with the run's overrides. The GLB is also
// written beside the results. "" and the reason in `note` when the model cannot be had.
std::string reportAnimation(const std::filesystem::path& csv, const std::filesystem::path& summary, std::string& note) {
  try {
    const RunProvenance p = readRunProvenance(summary.string());
    std::string model = p.modelFile;
    if (model.empty()) {  // "odyn run NAME ...": a built-in model
      std::istringstream words(p.commandLine);
      std::string w;
      for (int k = 0; k < 3 && words >> w; ++k) model = w;
    }
    std::vector<ParameterOverride> overrides;
    for (const std::string& o : p.overrides) overrides.push_back(ParameterOverride::parse(o));
    const LoadedModel lm = loadAny(model, overrides);
    const PoseHistory h = readPoseHistory(csv.string(), *lm.model);
    if (h.frames() == 0) throw Error("the results hold no rows");
    std::filesystem::path glb = csv;
    glb.replace_extension(".glb");
    writeGltfAnimation(glb.string(), *lm.model, h, generatorName());
    std::ifstream in(glb, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  } catch (const std::exception& e) {
    note = e.what();
    return "";
  }
}

// `odyn report DIR`: DIR/report.html, one section per run summary in DIR (its results CSV
// beside it), with the summary, plots and the animation.
struct ReportArgs {
  std::string dir, out, channels;
  bool noAnimation = false;
};

int reportCommand(const ReportArgs& a) {
  const std::filesystem::path dir = a.dir;
  std::string out = a.out;
  const std::vector<std::string> channels = splitList(a.channels);
  const bool animate = !a.noAnimation;
  if (!std::filesystem::is_directory(dir)) throw UsageError("report needs a results folder, '" + dir.string() + "' is not one");
  std::vector<std::filesystem::path> summaries;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string f = e.path().filename().string();
    if (f.size() > 13 && f.compare(f.size() - 13, 13, "_summary.json") == 0) summaries.push_back(e.path());
  }
  std::sort(summaries.begin(), summaries.end());
  if (summaries.empty()) throw InputError(dir.string(), 0, 0, "no run summary (*_summary.json) in this folder");
  std::vector<ReportRun> runs;
  for (const auto& summary : summaries) {
    const std::string f = summary.filename().string();
    ReportRun run;
    run.title = f.substr(0, f.size() - 13);
    run.summaryPath = summary.string();
    const std::filesystem::path csv = dir / (run.title + ".csv");
    if (!std::filesystem::exists(csv))
      throw InputError(summary.string(), 0, 0, "no results CSV '" + csv.string() + "' beside it (odyn report reads CSV results; "
                                               "an HDF5 run's report needs the run again with --format csv)");
    run.resultsPath = csv.string();
    run.results = readResultCsv(csv.string());
    if (animate) run.glb = reportAnimation(csv, summary, run.animationNote);
    else run.animationNote = "--no-animation";
    if (run.glb.empty()) std::cout << "warning: " << run.title << ": no animation: " << run.animationNote << "\n";
    runs.push_back(std::move(run));
  }
  if (out.empty()) out = (dir / "report.html").string();
  try {
    writeHtmlReport(out, runs, channels, generatorName());
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  std::cout << "wrote " << out << ": " << runs.size() << " run(s)\n";
  return kExitOk;
}

// `odyn study` is the Python package's (Dask lives there): hand the arguments to
// `python3 -m odyn study` (ODYN_PYTHON names another interpreter).
int studyCommand(const std::vector<std::string>& args) {
  const char* env = std::getenv("ODYN_PYTHON");
  const std::string python = env && *env ? env : "python3";
  std::vector<std::string> argvStrings = {python, "-m", "odyn"};
  argvStrings.insert(argvStrings.end(), args.begin(), args.end());
  std::vector<char*> argvPointers;
  for (std::string& a : argvStrings) argvPointers.push_back(a.data());
  argvPointers.push_back(nullptr);
  execvp(python.c_str(), argvPointers.data());
  std::cerr << "odyn: study needs Python with the odyn package (pip install . in this source tree): cannot run '"
            << python << "'\n";
  return kExitUsage;
}



struct RunArgs {
  ModelArgs m;
  std::string out = "out", integrator, inputs, animation, format = "csv", channels;
  std::optional<double> tEnd, dt, rtol, atol, maxStep, initialStep, maxWallTime, fixedStep, jacobianRefresh;
  std::optional<bool> settle;
  bool quiet = false, noMetrics = false;
  std::vector<std::string> commandLine;
};

// `odyn run`: the model file's simulation settings, each overridden by its option.
int runCommand(const RunArgs& a) {
  LoadedModel lm = loadAny(a.m.model, a.m.overrides());
  const std::string integrator = a.fixedStep ? "fixed" : !a.integrator.empty() ? a.integrator : lm.simulation.integrator;
  const double tEnd = a.tEnd.value_or(lm.simulation.tEnd), dt = a.dt.value_or(lm.simulation.outputInterval);
  IntegratorOptions opt;
  opt.rtol = a.rtol.value_or(lm.simulation.rtol);
  opt.atol = a.atol.value_or(lm.simulation.atol);
  opt.maxStep = a.maxStep.value_or(lm.simulation.maxStep);
  opt.initialStep = a.initialStep.value_or(lm.simulation.initialStep);
  opt.maxWallSeconds = a.maxWallTime.value_or(lm.simulation.maxWallTime);
  opt.fixedStep = a.fixedStep.value_or(lm.simulation.fixedStep);
  if (a.jacobianRefresh) {
    const double n = *a.jacobianRefresh;
    if (!(n >= 1 && n <= 1e6) || n != std::floor(n)) throw UsageError("--jacobian-refresh needs a whole number from 1 to 1e6");
    opt.fixedStepRefresh = static_cast<int>(n);
  }
  ResultOptions results;
  results.format = resultFormatOption(a.format);
  results.channels = splitList(a.channels);
  if (!a.channels.empty() && results.channels.empty()) throw UsageError("--channels needs at least one pattern");
  // Tolerances the file and the command line leave open: the integrator's default.
  if (opt.rtol == 0) opt.rtol = defaultTolerance(integrator);
  if (opt.atol == 0) opt.atol = defaultTolerance(integrator);
  if (!(dt > 0) || !(tEnd >= 0) || !(opt.rtol > 0) || !(opt.atol > 0) || !(opt.maxStep > 0) || !(opt.fixedStep > 0) ||
      !(opt.initialStep >= 0) || !(opt.maxWallSeconds >= 0))
    throw UsageError("--dt, --rtol, --atol and --max-step, --fixed-step must be > 0, --t-end, --initial-step and --max-wall-time >= 0");
  if (tEnd / dt > 1e8) throw UsageError("--t-end / --dt asks for more than 1e8 output rows");
  std::optional<InputSignal> signal;
  if (!a.inputs.empty()) {
    signal = InputSignal::readCsv(a.inputs);
    checkSignal(*signal, a.inputs, lm.inputs);
  }
  RunProvenance provenance;
  provenance.commandLine = "odyn";
  for (const std::string& w : a.commandLine) provenance.commandLine += " " + w;
  if (std::filesystem::is_regular_file(a.m.model)) provenance.modelFile = a.m.model;
  provenance.overrides = a.m.sets;
  provenance.inputsFile = a.inputs;
  provenance.modelWarnings = lm.warnings;
  for (const std::string& w : lm.warnings) std::cout << "warning: " << w << "\n";
  return run(lm.name, a.out, integrator, tEnd, dt, opt, a.quiet, a.settle.value_or(lm.simulation.settle), lm.simulation.initialSpeed,
             std::move(lm.model), provenance, signal ? &*signal : nullptr, lm.inputs, a.animation, results,
             a.noMetrics ? std::vector<ManeuverMetricSpec>{} : lm.metrics);
}

// A number option: parsed by optionNumber (finite, the option named in the error).
void numberOption(CLI::App* command, const std::string& name, std::optional<double>& into, const std::string& help) {
  command->add_option_function<std::string>(name, [&into, name](const std::string& text) { into = optionNumber(name, text); }, help)
      ->type_name("NUMBER");
}

void modelOptions(CLI::App* command, ModelArgs& m) {
  command->add_option("MODEL", m.model, "a model file (docs/model-format.md) or a built-in model")->required();
  command->add_option("--set", m.sets, "element.key=value: override a model-file parameter (repeatable)")
      ->allow_extra_args(false)
      ->type_name("ELEMENT.KEY=VALUE");
}

void settleOptions(CLI::App* command, std::optional<bool>& settle) {
  command->add_flag_callback("--settle", [&settle] { settle = true; }, "static equilibrium first");
  command->add_flag_callback("--no-settle", [&settle] { settle = false; }, "no static equilibrium first");
}

// Every command's arguments, parsed by CLI11 into the command's structure.
struct CommandLine {
  CLI::App app{"odyn: full-vehicle dynamics in one DAE (odyn --help for the commands)", "odyn"};
  ModelArgs check, info;
  bool schema = false;
  RunArgs run;
  KinematicsArgs kinematics;
  AnimateArgs animate;
  ReportArgs report;
  ExportArgs exportFmu;
  LinearizeArgs linearize;

  CommandLine() {
    app.require_subcommand(1);
    modelOptions(app.add_subcommand("check", "assemble MODEL and report its degrees of freedom"), check);
    CLI::App* i = app.add_subcommand("info", "the elements, their states and the output channels; --schema: element kinds");
    i->add_option("MODEL", info.model, "a model file or a built-in model; with --schema an element kind");
    i->add_option("--set", info.sets, "element.key=value")->allow_extra_args(false);
    i->add_flag("--schema", schema, "the model-file element kinds, or one kind's keys with units and defaults");
    addRun();
    addKinematics();
    CLI::App* a = app.add_subcommand("animate", "the glTF 2.0 animation of a run's results");
    a->add_option("RESULTS", animate.results, "a results CSV of odyn run")->required();
    a->add_option("-o", animate.out, "the .glb to write")->required();
    a->add_option("--model", animate.model, "the model (default: the one the run's summary names)");
    a->add_option("--set", animate.sets, "element.key=value")->allow_extra_args(false);
    CLI::App* r = app.add_subcommand("report", "DIR/report.html: each run's summary, plots and animation");
    r->add_option("DIR", report.dir, "a folder of run results")->required();
    r->add_option("-o", report.out, "the page to write (DIR/report.html)");
    r->add_option("--channels", report.channels, "the channels to plot, globs P,...");
    r->add_flag("--no-animation", report.noAnimation, "no animation");
    addExport();
    addLinearize();
  }

  void addRun() {
    CLI::App* c = app.add_subcommand("run", "dynamic simulation: DIR/MODEL.csv and DIR/MODEL_summary.json");
    modelOptions(c, run.m);
    c->add_option("-o", run.out, "output folder (out)");
    c->add_option("--integrator", run.integrator, "pece, ida, ida-dense or fixed (the file's, else pece)");
    numberOption(c, "--t-end", run.tEnd, "end time, s");
    numberOption(c, "--dt", run.dt, "output interval, s");
    numberOption(c, "--rtol", run.rtol, "relative tolerance");
    numberOption(c, "--atol", run.atol, "absolute tolerance");
    numberOption(c, "--max-step", run.maxStep, "largest step, s");
    numberOption(c, "--initial-step", run.initialStep, "first step, s");
    numberOption(c, "--max-wall-time", run.maxWallTime, "stop after this wall time, s");
    numberOption(c, "--fixed-step", run.fixedStep, "the fixed-step real-time integrator with this step, s");
    numberOption(c, "--jacobian-refresh", run.jacobianRefresh, "fixed step: the Jacobian refreshed over N steps (10)");
    c->add_option("--inputs", run.inputs, "the model's inputs over time, a CSV time,name,...");
    c->add_option("--animation", run.animation, "the bodies' motion as a glTF 2.0 binary (.glb)");
    c->add_option("--format", run.format, "csv or hdf5 (csv)");
    c->add_option("--channels", run.channels, "only the channels matching these globs, P,...");
    c->add_flag("--quiet", run.quiet, "no progress display");
    c->add_flag("--no-metrics", run.noMetrics, "skip the model file's maneuver metrics");
    settleOptions(c, run.settle);
  }

  void addKinematics() {
    CLI::App* c = app.add_subcommand("kinematics", "kinematic analysis over time of a fully driven MODEL");
    modelOptions(c, kinematics.m);
    c->add_option("-o", kinematics.out, "output folder (out)");
    numberOption(c, "--t-end", kinematics.tEnd, "end time, s (1)");
    numberOption(c, "--dt", kinematics.dt, "output interval, s (0.01)");
    c->add_option("--format", kinematics.format, "csv or hdf5 (csv)");
    c->add_option("--channels", kinematics.channels, "only the channels matching these globs, P,...");
    c->add_option("--animation", kinematics.animation, "the motion as a glTF 2.0 binary (.glb)");
  }

  void addExport() {
    CLI::App* c = app.add_subcommand("export-fmu", "an FMI 2.0 co-simulation FMU of MODEL");
    modelOptions(c, exportFmu.m);
    c->add_option("-o", exportFmu.out, "the .fmu to write")->required();
    c->add_option("--integrator", exportFmu.integrator, "pece, ida, ida-dense or fixed (the file's)");
    numberOption(c, "--rtol", exportFmu.rtol, "relative tolerance");
    numberOption(c, "--atol", exportFmu.atol, "absolute tolerance");
    numberOption(c, "--fixed-step", exportFmu.fixedStep, "the fixed-step integrator with this step, s");
    c->add_option("--fmu-binary", exportFmu.binary, "the FMU binary to pack (odyn_fmu2.so beside odyn)");
  }

  void addLinearize() {
    CLI::App* c = app.add_subcommand("linearize", "A, B, C, D, the modes and the frequency responses");
    modelOptions(c, linearize.m);
    c->add_option("-o", linearize.out, "output folder (out)");
    numberOption(c, "--at", linearize.at, "at time T of a run from the start, s");
    numberOption(c, "--speed", linearize.speed, "rolling start, m/s");
    c->add_option("--integrator", linearize.integrator, "the integrator of that run");
    numberOption(c, "--rtol", linearize.rtol, "relative tolerance of that run");
    numberOption(c, "--atol", linearize.atol, "absolute tolerance of that run");
    c->add_option("--inputs", linearize.inputs, "model inputs for B, D, a,b (all)");
    c->add_option("--outputs", linearize.outputs, "result channels for C, D, c,d");
    numberOption(c, "--step", linearize.step, "central-difference step relative to max(1, |value|) (1e-5)");
    c->add_option("--bode", linearize.bode, "frequency grid in Hz, FMIN,FMAX,N (0.1,100,200)");
    settleOptions(c, linearize.settle);
  }

  // The command's names, for a mistyped one.
  std::vector<std::string> commandNames() const {
    std::vector<std::string> out = {"study"};
    for (const CLI::App* c : app.get_subcommands([](const CLI::App*) { return true; })) out.push_back(c->get_name());
    return out;
  }
};

// A CLI11 parse error as odyn reports it: the option named, with the nearest one for an
// unknown option.
std::string parseErrorMessage(const CLI::ParseError& e, const CLI::App& app) {
  if (dynamic_cast<const CLI::ExtrasError*>(&e) == nullptr) return e.what();
  for (const CLI::App* c : app.get_subcommands()) {
    const std::vector<std::string> extras = c->remaining();
    if (extras.empty()) continue;
    std::vector<std::string> known;
    for (const CLI::Option* o : c->get_options()) {
      for (const std::string& n : o->get_lnames()) known.push_back("--" + n);
      for (const std::string& n : o->get_snames()) known.push_back("-" + n);
    }
    const std::string& word = extras.front();
    if (!word.empty() && word[0] == '-') return "unknown option '" + word + "'" + didYouMean(word, known) + " (odyn " + c->get_name() + " --help)";
    return "unexpected argument '" + word + "' (odyn " + c->get_name() + " --help)";
  }
  return e.what();
}

int dispatch(const CommandLine& cl) {
  const CLI::App* c = cl.app.get_subcommands().front();
  const std::string name = c->get_name();
  if (name == "check") return check(cl.check.model, cl.check.overrides());
  if (name == "info" && cl.schema) return schema(cl.info.model);
  if (name == "info") {
    if (cl.info.model.empty()) throw UsageError("info needs MODEL (or --schema)");
    return info(cl.info.model, cl.info.overrides());
  }
  if (name == "run") return runCommand(cl.run);
  if (name == "kinematics") return kinematics(cl.kinematics);
  if (name == "animate") return animateCommand(cl.animate);
  if (name == "report") return reportCommand(cl.report);
  if (name == "export-fmu") return exportFmuCommand(cl.exportFmu);
  return linearizeCommand(cl.linearize);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    usage(args.empty() ? std::cerr : std::cout);
    return args.empty() ? kExitUsage : kExitOk;
  }
  if (args[0] == "--version") {
    std::cout << "odyn " << ODYN_VERSION << "\n";
    return kExitOk;
  }
  try {
    if (args[0] == "study") return studyCommand(args);  // Python's own parser
    CommandLine cl;
    const std::vector<std::string> commands = cl.commandNames();
    if (std::find(commands.begin(), commands.end(), args[0]) == commands.end())
      throw UsageError("unknown command '" + args[0] + "'" + didYouMean(args[0], commands) + " (odyn --help lists them)");
    cl.run.commandLine = args;
    try {
      cl.app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
      return cl.app.exit(e);
    } catch (const CLI::ParseError& e) {
      throw UsageError(parseErrorMessage(e, cl.app));
    }
    return dispatch(cl);
  } catch (const UsageError& e) {
    std::cerr << "odyn: " << e.what() << "\n";
    return kExitUsage;
  } catch (const OverrideError& e) {
    std::cerr << "odyn: " << e.what() << "\n";
    return kExitUsage;
  } catch (const OutputError& e) {
    std::cerr << "odyn: output failed: " << e.what() << "\n";
    return kExitOutputFailed;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "odyn: output failed: " << e.what() << "\n";
    return kExitOutputFailed;
  } catch (const InputError& e) {
    std::cerr << "odyn: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const ModelError& e) {
    std::cerr << "odyn: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const AnalysisError& e) {
    std::cerr << "odyn: analysis failed: " << e.what() << "\n";
    return kExitAnalysisFailed;
  } catch (const std::exception& e) {
    std::cerr << "odyn: error: " << e.what() << "\n";
    return kExitBadInput;
  }
}
