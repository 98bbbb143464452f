#include "odyn/integrators/RunScaffold.h"

#include <algorithm>

namespace odyn {

RunScaffold::RunScaffold(DynamicSystem& sys, State& state, double tEnd, const IntegratorOptions& opt,
                         const std::vector<EventFunction*>& userEvents)
    : sys_(sys), state_(state), events_(userEvents), inputs_(sys.model().inputFeatures(), opt.maxStep),
      watchdog_(state.t, tEnd, opt.maxWallSeconds, opt.maxSteps), violationLimit_(opt.violationLimit()),
      singularBefore_(sys.singularSolves()), wall0_(std::chrono::steady_clock::now()) {
  const Model& model = sys.model();
  if (state.modes.empty()) state.modes = model.initialModes();
  sys.setModes(state.modes);
  if (state.z.size() != sys.nz()) state.z = model.initialPowertrainStates();
  for (EventFunction* e : sys.elementEvents()) events_.push_back(e);
}

std::string RunScaffold::checkRequest(double tEnd, double outputInterval) const {
  if (!(outputInterval > 0) || !(tEnd >= state_.t))
    return atTime(state_.t) + "the output interval must be positive and the end time not before the start";
  return "";
}

bool RunScaffold::track(const State& s) {
  IntegratorStats& st = result_.stats;
  const auto [pv, vv] = sys_.violations(s.t, s.q, s.v);
  st.maxPositionViolation = std::max(st.maxPositionViolation, pv);
  st.maxVelocityViolation = std::max(st.maxVelocityViolation, vv);
  if (!(pv <= violationLimit_) && violated_.empty())
    violated_ = atTime(s.t) + "the constraints are violated beyond " + std::to_string(violationLimit_) + ": " +
                sys_.describeViolations(violationLimit_);
  return violated_.empty();
}

bool RunScaffold::write(const State& s, OutputSink* sink) {
  track(s);
  if (sink) sink->output(s, sys_);
  return violated_.empty();
}

void RunScaffold::absorb(const RunResult& nested) {
  for (const auto& e : nested.events) result_.events.push_back(e);
  for (const auto& w : nested.warnings) result_.warn(w);
  for (const auto& w : nested.rowSwitches) result_.switchedRows(w);
  result_.stats.addOutcome(nested.stats);
}

RunResult RunScaffold::finish(const std::string& message) {
  result_.t = state_.t;
  result_.stats.singularSolves = sys_.singularSolves() - singularBefore_;
  result_.completed = message.empty();
  result_.message = message.empty() ? "completed" : message;
  result_.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
  return result_;
}

}  // namespace odyn
