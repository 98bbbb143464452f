#pragma once
// The interface every integrator offers: the same model, output, events and statistics.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "odyn/math/TimeFunction.h"
#include "odyn/system/AugmentedSystem.h"
#include "odyn/system/DynamicSystem.h"
#include "odyn/system/EventFunction.h"
#include "odyn/system/State.h"

namespace odyn {

/// The linear algebra of coordinate partitioning (PECE, the fixed-step integrator, the
/// linearization): dense for models whose Jacobian has at most
/// kDensePartitionEntries entries, sparse beyond (Automatic), or either one.
enum class PartitionAlgebra { Automatic, Dense, Sparse };
inline constexpr long kDensePartitionEntries = 50000;

struct IntegratorOptions {
  double rtol = 1e-6;         ///< relative tolerance on the integrated (differential) states
  double atol = 1e-8;         ///< absolute tolerance, in the states' units
  double initialStep = 0.0;   ///< s; 0 lets the integrator choose
  double maxStep = INFINITY;  ///< s
  long maxSteps = 10'000'000;
  double fixedStep = 1e-3;    ///< s, the fixed-step integrator's step (the others ignore it)
  int fixedStepRefresh = 10;  ///< steps over which the fixed-step integrator refreshes its whole Jacobian
  double eventTolerance = 1e-12;  ///< s, width of the bracket an event time is located in
  /// IDA: absolute weight of the algebraic variables (multipliers) in the corrector's
  /// convergence test; they are never in the error test.
  double algebraicAtol = 1.0;
  /// Wall-clock seconds after which the run stops with a message (0: no limit).
  double maxWallSeconds = 0.0;
  /// Largest constraint violation |Phi| (every row, the redundant ones too) a run may show
  /// at an output or step before it stops with the equations named; 0 means
  /// max(1e-6, 1e3 atol). A dropped redundant row that is in fact inconsistent (two
  /// distance constraints that lock a body) shows up here.
  double maxViolation = 0.0;
  PartitionAlgebra partition = PartitionAlgebra::Automatic;
  double violationLimit() const { return maxViolation > 0 ? maxViolation : std::max(1e-6, 1e3 * atol); }
};

/// The step control's view of the model's inputs (Model::inputFeatures): where to stop and
/// restart, and the largest step at a time.
class InputSchedule {
 public:
  InputSchedule(const std::vector<TimeFeature>& features, double maxStep);
  /// The first feature boundary after t (INFINITY when none).
  double nextStop(double t) const;
  /// The largest step allowed from t on: the options' maxStep, or less inside a feature.
  double maxStepAt(double t) const;

 private:
  std::vector<TimeFeature> features_;
  std::vector<double> stops_;
  double maxStep_;
};

/// The message of a run stopped by requestStop() (core/StopRequest.h) begins with this.
inline constexpr const char* kInterrupted = "interrupted: a stop was requested";

/// Stops a run that no longer advances: a wall-clock limit, and a floor on the progress
/// of time over a window of steps (a step size stuck near the time resolution, or events
/// firing again and again at one instant).
class ProgressWatchdog {
 public:
  /// maxSteps: the step limit; a run whose rate of progress over the last window would
  /// need more steps than that to reach tEnd is stopped now, not after hours.
  ProgressWatchdog(double t0, double tEnd, double maxWallSeconds, long maxSteps);
  /// Call after every step or event; returns a message when the run must stop, else "".
  std::string check(double t, long steps);
  static constexpr long kWindow = 5000;  ///< steps (or events) over which progress is judged

 private:
  double tEnd_, span_, maxWall_;
  long maxSteps_;
  double tWindow_;
  long stepsWindow_ = 0;
  std::chrono::steady_clock::time_point wall0_;
};

struct IntegratorStats {
  long steps = 0;
  long rejectedSteps = 0;
  long functionEvaluations = 0;   ///< right-side (PECE) or residual (IDA) evaluations
  long jacobianEvaluations = 0;
  long factorizations = 0;        ///< iteration-matrix factorizations
  long repartitions = 0;          ///< coordinate re-partitionings (PECE)
  long events = 0;
  long singularSolves = 0;        ///< eq. 7 solves at a singular configuration (minimum norm)
  double maxPositionViolation = 0.0;  ///< largest |Phi| over every output and step
  double maxVelocityViolation = 0.0;  ///< largest |Phi_q v - nu|

  /// Adds another run's work: steps, rejections, evaluations, Jacobians, factorizations,
  /// re-partitions.
  void addWork(const IntegratorStats& o) {
    steps += o.steps;
    rejectedSteps += o.rejectedSteps;
    functionEvaluations += o.functionEvaluations;
    jacobianEvaluations += o.jacobianEvaluations;
    factorizations += o.factorizations;
    repartitions += o.repartitions;
  }
  /// Adds another run's events and takes the larger violations.
  void addOutcome(const IntegratorStats& o) {
    events += o.events;
    maxPositionViolation = std::max(maxPositionViolation, o.maxPositionViolation);
    maxVelocityViolation = std::max(maxVelocityViolation, o.maxVelocityViolation);
  }
};

/// Receives the state at each output time. It may evaluate the system (accelerations,
/// reactions) through `system`.
class OutputSink {
 public:
  virtual ~OutputSink() = default;
  virtual void output(const State& state, DynamicSystem& system) = 0;
};

struct EventRecord {
  std::string name;
  double t = 0.0;
};

struct RunResult {
  bool completed = false;   ///< reached tEnd
  double t = 0.0;           ///< time reached
  std::string message;      ///< termination reason ("completed" or the error)
  IntegratorStats stats;
  std::vector<EventRecord> events;
  /// What the integrator could not guarantee although it went on (each "at t = ... s: ...");
  /// the first kMaxWarnings are kept, warningCount counts them all.
  std::vector<std::string> warnings;
  /// Each time the redundant rows were chosen anew during the run ("at t = ... s: dropped
  /// <equations>"); the first kMaxWarnings are kept.
  std::vector<std::string> rowSwitches;
  long rowSwitchCount = 0;
  long warningCount = 0;
  static constexpr std::size_t kMaxWarnings = 20;
  void warn(const std::string& w) {
    ++warningCount;
    if (warnings.size() < kMaxWarnings) warnings.push_back(w);
  }
  void switchedRows(const std::string& what) {
    ++rowSwitchCount;
    if (rowSwitches.size() < kMaxWarnings) rowSwitches.push_back(what);
  }
  double wallSeconds = 0.0;
  /// The wall-clock time of every step, s: filled by the fixed-step integrator, for the
  /// real-time figures (stepTiming), empty for the others.
  std::vector<double> stepWallSeconds;
  /// This run continued by `next` (a run in segments, the inputs changed between them):
  /// the work and outcomes added, the end (completed, t, message) next's.
  void append(const RunResult& next) {
    for (const auto& e : next.events) events.push_back(e);
    for (const auto& w : next.warnings) warn(w);
    warningCount += next.warningCount - static_cast<long>(next.warnings.size());
    for (const auto& w : next.rowSwitches) switchedRows(w);
    rowSwitchCount += next.rowSwitchCount - static_cast<long>(next.rowSwitches.size());
    stats.addWork(next.stats);
    stats.addOutcome(next.stats);
    stats.singularSolves += next.stats.singularSolves;
    completed = next.completed;
    t = next.t;
    message = next.message;
    wallSeconds += next.wallSeconds;
    stepWallSeconds.insert(stepWallSeconds.end(), next.stepWallSeconds.begin(), next.stepWallSeconds.end());
  }
};

/// The real-time figures of a fixed-step run: wall time per step against a deadline.
struct StepTiming {
  long steps = 0;
  double mean = 0, p99 = 0, max = 0;  ///< s
  long overDeadline = 0;              ///< steps that took longer than the deadline
};
StepTiming stepTiming(const std::vector<double>& stepWallSeconds, double deadline);

/// "at t = <t> s: ", the prefix of every integrator failure message.
std::string atTime(double t);

/// Output times t0 + k dt for k = 1..N, the N-th exactly tEnd (N = ceil((tEnd - t0)/dt)).
class OutputSchedule {
 public:
  OutputSchedule(double t0, double tEnd, double dt);
  bool done() const { return k_ > n_; }
  double next() const { return k_ >= n_ ? tEnd_ : t0_ + static_cast<double>(k_) * dt_; }
  void advance() { ++k_; }

 private:
  double t0_, tEnd_, dt_;
  long k_ = 1, n_ = 0;
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual std::string name() const = 0;
  /// Makes the initial state consistent (assembly, velocity analysis), then integrates to
  /// tEnd, calling sink at t0 and every outputInterval (and at tEnd). On failure the state
  /// holds the last accepted point and the result says why; outputs already sent stay valid.
  virtual RunResult run(DynamicSystem& system, State& state, double tEnd, double outputInterval,
                        OutputSink* sink, const std::vector<EventFunction*>& events) = 0;
};

}  // namespace odyn
