#pragma once
// RunScaffold: what every integrator's run shares, written once. It holds the result and
// its statistics, the event list (the caller's and the elements'), the inputs' step
// schedule and the progress watchdog; it checks the output request, tracks the constraint
// violations at every output and step, writes outputs and fills in the termination.
// The integrators (PECE, IDA) only step.
#include <chrono>
#include <string>
#include <vector>

#include "odyn/integrators/Integrator.h"

namespace odyn {

class RunScaffold {
 public:
  /// Sets the state's modes (initial ones when empty) and powertrain states into the system.
  RunScaffold(DynamicSystem& system, State& state, double tEnd, const IntegratorOptions& options,
              const std::vector<EventFunction*>& userEvents);

  RunResult& result() { return result_; }
  IntegratorStats& stats() { return result_.stats; }
  /// The caller's events, then the elements' own.
  const std::vector<EventFunction*>& events() const { return events_; }
  const InputSchedule& inputs() const { return inputs_; }
  ProgressWatchdog& watchdog() { return watchdog_; }

  /// "" or why the request cannot run (non-positive output interval, end before start).
  std::string checkRequest(double tEnd, double outputInterval) const;
  /// Records the violations at s; false (and violated() says why) when |Phi| exceeds the
  /// limit: a redundant row that is not, an input the constraints cannot follow.
  bool track(const State& s);
  const std::string& violated() const { return violated_; }
  /// Tracks s and hands it to the sink; false when a violation stops the run.
  bool write(const State& s, OutputSink* sink);
  /// Adds what a nested run (IDA's PECE pass) reports: events, warnings, row switches and
  /// violation maxima (its step counts are the caller's to add).
  void absorb(const RunResult& nested);
  /// The result, with `message` ("" = completed) and the time the state reached.
  RunResult finish(const std::string& message);

 private:
  DynamicSystem& sys_;
  State& state_;
  RunResult result_;
  std::vector<EventFunction*> events_;
  InputSchedule inputs_;
  ProgressWatchdog watchdog_;
  double violationLimit_;
  std::string violated_;
  long singularBefore_;
  std::chrono::steady_clock::time_point wall0_;
};

}  // namespace odyn
