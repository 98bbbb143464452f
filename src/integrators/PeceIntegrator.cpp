#include "odyn/integrators/PeceIntegrator.h"

#include <Eigen/LU>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

#include "odyn/core/Error.h"
#include "CoordinatePartition.h"
#include "PartitionedOde.h"
#include "odyn/integrators/RunScaffold.h"
#include "odyn/math/ConditionEstimate.h"
#include "odyn/system/Evaluation.h"
#include "odyn/system/KinematicAnalysis.h"

namespace odyn {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// How far (in tolerance weights) the final projection of a step may move the dependent
// coordinates before the step is retried smaller. 1 would error-control them like the
// independent ones and cost Andrews' mechanism 92760 steps instead of 419 (the dependent
// coordinates there move faster than the chosen independent one); 10 costs 427 and still
// catches the 1e2-1e5 amplification near a singular pose.
constexpr double kDependentAllowance = 10.0;

// One PECE run: the partition, the Adams stepper over y = [q; qdot; z], events located on
// the dense output, outputs by interpolation. The shared parts (result, violations,
// outputs, events list, watchdog) are the scaffold's.
class PeceRun {
 public:
  PeceRun(const IntegratorOptions& opt, DynamicSystem& sys, State& state, double tEnd,
          const std::vector<EventFunction*>& events)
      : opt_(opt), sys_(sys), model_(sys.model()), state_(state), tEnd_(tEnd), run_(sys, state, tEnd, opt, events),
        st_(run_.stats()), nq_(model_.numCoordinates()), nz_(sys.nz()), part_(sys, st_, opt.partition),
        stepper_(AdamsStepper::Options{opt.rtol, opt.atol, opt.maxStep, AdamsStepper::kMaxOrder}),
        ode_(sys, part_, st_), q_(ode_.q), qd_(ode_.qd), z_(ode_.z), lastFailure_(ode_.lastFailure) {
    y_.resize(2 * nq_ + nz_);
    singularSeen_ = sys.singularSolves();
    rhs_ = [this](double t, const Vec& y, Vec& f) { return evaluate(t, y, f); };
    stepper_.setAcceptanceCheck([this](const Vec& yc) { return dependentError(yc); });
  }

  RunResult run(double outputInterval, OutputSink* sink);

 private:
  bool evaluate(double t, const Vec& y, Vec& f);
  double dependentError(const Vec& yc) const;
  void start();
  bool stateAt(double t, State& s);
  double eventValue(EventFunction& e, const State& s) {
    sys_.violations(s.t, s.q, s.v);  // leaves the kinematics of s in the workspace
    return e.value(s, sys_);
  }
  // Every event's value at s, with the kinematics of s evaluated once for all of them (an
  // event function leaves the workspace at the same state: issue 12's profile had the
  // repeated evaluation at 9.6 % of the coupled car's run).
  void eventValues(const State& s, std::vector<double>& g) {
    const auto& evs = run_.events();
    if (evs.empty()) return;
    sys_.violations(s.t, s.q, s.v);
    for (std::size_t e = 0; e < evs.size(); ++e) g[e] = evs[e]->value(s, sys_);
  }
  void resetEventValues() { eventValues(state_, gPrev_); }
  std::string restart();
  std::string stepFailed(AdamsStepper::Status status, bool& goOn);
  const State& acceptStep();
  std::string locateEvent(std::size_t e, const State& now, double gNow, double& tEvent);
  int firstEvent(const State& now, double& tEvent, std::string& failed);
  std::string writeOutputsUpTo(double tUpTo, double tn, const State& now, OutputSink* sink);
  std::string handleEvent(std::size_t e, double tEvent, const State& now);

  const IntegratorOptions& opt_;
  DynamicSystem& sys_;
  const Model& model_;
  State& state_;
  double tEnd_;
  RunScaffold run_;
  IntegratorStats& st_;
  const int nq_, nz_;
  CoordinatePartition part_;
  AdamsStepper stepper_;
  AdamsStepper::Rhs rhs_;
  PartitionedOde ode_;
  Vec &q_, &qd_, &z_;  // ode_'s projected state
  Vec y_, f_;
  State now_;  // the state at the end of the last accepted step
  std::string& lastFailure_;  // why the last evaluation failed (ode_'s), for the final message
  std::vector<double> gPrev_, gNow_;
  std::unique_ptr<OutputSchedule> schedule_;
  long rejectedBefore_ = 0, overridesSeen_ = 0, singularSeen_ = 0, rejectedAtRowCheck_ = 0;
  double rcondAtChoice_ = 0;  // eq. 7's rcond where the rows were chosen
  double lastSwitchTime_ = -INFINITY;
  bool keptRowsLostRank();
  bool betterRows(bool repartitioned);
  std::string rowsAndPartition();
};

// f(t, y) for y = [q; qdot; z]: the partitioned ODE's.
bool PeceRun::evaluate(double t, const Vec& y, Vec& f) { return ode_.evaluate(t, y, f); }

// The error estimate covers the independent coordinates only. The final projection of a
// step shows the dependent ones' error: how far it moved them from their integrated
// values. Near a singular pose the dependent block amplifies every error in w, and a step
// that moved them by more than the tolerance allows is retried smaller (issue 10).
// What the projection can resolve sets a floor: the Newton tolerance and the rounding of
// the dependent solve, both amplified by 1/rcond of the dependent block.
double PeceRun::dependentError(const Vec& yc) const {
  if (nq_ == 0) return 0.0;
  const double amplification = 1.0 / std::max(part_.lastRcond(), 1e-300);
  // Rounding is norm-wise: a component's floor scales with the largest of its kind.
  const double scaleQ = yc.head(nq_).cwiseAbs().maxCoeff(), scaleV = yc.segment(nq_, nq_).cwiseAbs().maxCoeff();
  double worst = 0;
  for (int i = 0; i < 2 * nq_; ++i) {
    const double projected = i < nq_ ? q_[i] : qd_[i - nq_];
    const double floor = (PeceIntegrator::kPositionTolerance + 10 * kEps * (1 + (i < nq_ ? scaleQ : scaleV))) * amplification;
    const double allowed = opt_.rtol * std::abs(yc[i]) + opt_.atol + floor;
    const double r = std::abs(projected - yc[i]) / allowed;
    if (!(r <= worst)) worst = r;
  }
  return worst / kDependentAllowance;
}

// (Re)starts at the current state: after the start and after every event.
void PeceRun::start() {
  stepper_.setMaxStep(run_.inputs().maxStepAt(state_.t));
  sys_.selectIndependentRows(state_.t, state_.q);
  part_.choose(state_.t, state_.q);
  stepper_.setErrorMask(part_.errorMask(nz_));
  if (nz_ > 0) sys_.projectPowertrain(state_.t, state_.q, state_.v, state_.z);
  y_.head(nq_) = state_.q;
  Vec qd0;
  sys_.qdotFromV(state_.q, state_.v, qd0);
  y_.segment(nq_, nq_) = qd0;
  y_.tail(nz_) = state_.z;
  if (!rhs_(state_.t, y_, f_))
    throw AnalysisError(atTime(state_.t) + "cannot evaluate the initial accelerations" +
                        (lastFailure_.empty() ? std::string() : " (" + lastFailure_ + ")"));
  rcondAtChoice_ = sys_.eq7Rcond();
  if (!stepper_.start(state_.t, y_, f_, opt_.initialStep, rhs_))
    throw AnalysisError(atTime(state_.t) + "the starting step could not be evaluated");
}

// The consistent state at t inside the last step (for outputs and events).
bool PeceRun::stateAt(double t, State& s) {
  Vec yy;
  stepper_.interpolate(t, yy);
  if (!part_.project(t, yy, q_, qd_, /*probe=*/true)) return false;
  s.t = t;
  s.q = q_;
  sys_.vFromQdot(q_, qd_, s.v);
  s.modes = state_.modes;
  s.z = yy.tail(nz_);
  if (nz_ > 0) sys_.projectPowertrain(t, s.q, s.v, s.z);
  return true;
}

// A restart at the current state (new rows, an input's feature): "" or why it failed.
std::string PeceRun::restart() {
  try {
    start();
  } catch (const AnalysisError& e) {
    return e.what();
  }
  resetEventValues();
  return "";
}

// No step size worked. The kept rows may have become dependent while the full Jacobian
// kept its rank (an overconstrained loop that moves): choose them anew at the last accepted
// point and go on (goOn), once per point, if that gives a clearly better-conditioned set.
// Otherwise: why the run stops.
std::string PeceRun::stepFailed(AdamsStepper::Status status, bool& goOn) {
  goOn = false;
  std::string dropped;
  if (state_.t > lastSwitchTime_ && sys_.reselectRows(state_.t, state_.q, &dropped)) {
    lastSwitchTime_ = state_.t;
    run_.result().switchedRows(atTime(state_.t) + "redundant rows chosen anew after a failed step, dropped: " + dropped);
    goOn = true;
    return restart();
  }
  st_.rejectedSteps = rejectedBefore_ + stepper_.rejections();
  const std::string why = status == AdamsStepper::Status::StepSizeUnderflow
                              ? "the step size fell below the time resolution" +
                                    (lastFailure_.empty() ? std::string() : " (last evaluation failure: " + lastFailure_ + ")")
                              : "no step size gave an evaluable state (last: " + lastFailure_ + ")";
  return part_.diagnose(state_.t, state_.q, why);
}

// The last step solved eq. 7 at a singular configuration (minimum norm). At a true singular
// pose (a crank's dead centre) every choice of rows is singular for an instant, but the kept
// rows of an overconstrained loop that moves can lose rank while the full Jacobian keeps it,
// and minimum-norm solves would then let the state drift off the constraints: rows chosen
// anew when clearly better conditioned (reselectRows). True: restart with them.
bool PeceRun::keptRowsLostRank() {
  const long singular = sys_.singularSolves();
  if (singular == singularSeen_) return false;
  singularSeen_ = singular;
  std::string dropped;
  if (!(state_.t > lastSwitchTime_) || !sys_.reselectRows(state_.t, state_.q, &dropped)) return false;
  lastSwitchTime_ = state_.t;
  run_.result().switchedRows(atTime(state_.t) + "redundant rows chosen anew after the kept ones lost rank, dropped: " +
                             dropped);
  return true;
}

// Before that happens: the rows too are chosen anew when a fresh choice is clearly better
// (the redundant direction of a revolute's position rows turns from global x to y as a car
// yaws through 90 deg). Looked at when eq. 7's conditioning has fallen tenfold since the rows
// were chosen (its rcond comes with every factorization, so the test costs nothing), and then
// where the pose has moved on (every 8th repartition) or after every 20 rejected steps (the
// weakening rows amplify the projection's error). True: restart.
bool PeceRun::betterRows(bool repartitioned) {
  const double rc = sys_.eq7Rcond();
  if (!(rc < 0.1 * rcondAtChoice_)) return false;
  const long rejected = stepper_.rejections();
  if (!(repartitioned && st_.repartitions % 8 == 0) && rejected < rejectedAtRowCheck_ + 20) return false;
  rejectedAtRowCheck_ = rejected;
  std::string dropped;
  if (!(state_.t > lastSwitchTime_) || !sys_.switchToBetterRows(state_.t, state_.q, &dropped)) {
    rcondAtChoice_ = 3 * rc;  // looked at again after a further threefold fall
    return false;
  }
  lastSwitchTime_ = state_.t;
  run_.result().switchedRows(atTime(state_.t) + "redundant rows chosen anew, better conditioned at this pose, dropped: " +
                             dropped);
  return true;
}

// After an accepted step without an event: a restart with new rows, or a new partition when
// due. "" or why the run stops.
std::string PeceRun::rowsAndPartition() {
  if (keptRowsLostRank()) return restart();
  const bool repartition = part_.needRepartition();
  if (repartition) ++st_.repartitions;
  if (betterRows(repartition)) return restart();
  resetEventValues();
  if (!repartition) return "";
  try {
    part_.choose(state_.t, state_.q);
  } catch (const AnalysisError& e) {
    return e.what();
  }
  stepper_.setErrorMask(part_.errorMask(nz_));
  return "";
}

// The stepper's final E projected the accepted point into q, qd: keep that, check the
// partition's conditioning there, and return the new state.
const State& PeceRun::acceptStep() {
  ++st_.steps;
  const double tn = stepper_.t();
  if (stepper_.checkOverrides() > overridesSeen_) {
    overridesSeen_ = stepper_.checkOverrides();
    run_.result().warn(atTime(tn) + "the projection moved the dependent coordinates by more than the tolerance even at a "
                       "reduced step (rcond of the dependent block " + std::to_string(part_.lastRcond()) +
                       "): near a singular configuration, accuracy there is not guaranteed");
  }
  part_.checkConditioning();
  y_.head(nq_) = q_;
  y_.segment(nq_, nq_) = qd_;
  y_.tail(nz_) = z_;
  stepper_.replaceCurrent(y_);
  State& now = now_;
  now = state_;
  now.t = tn;
  now.q = q_;
  now.z = z_;
  sys_.vFromQdot(q_, qd_, now.v);
  return now;
}

// Event e's sign change over the last step (g = gNow at its end), located by Illinois on
// the dense output: tEvent is the first time past the crossing. "" or why it failed.
std::string PeceRun::locateEvent(std::size_t e, const State& now, double gNow, double& tEvent) {
  EventFunction& ev = *run_.events()[e];
  double a = stepper_.tPrevious(), b = now.t, ga = gPrev_[e], gb = gNow;
  int side = 0;
  State probe = now;
  for (int it = 0; it < 200 && b - a > opt_.eventTolerance; ++it) {
    double c = b - gb * (b - a) / (gb - ga);
    if (!(c > a && c < b)) c = 0.5 * (a + b);
    if (!stateAt(c, probe)) return part_.diagnose(c, q_, "no consistent state while locating event '" + ev.name() + "'");
    const double gc = eventValue(ev, probe);
    if ((gc < 0) == (gb < 0)) {
      b = c;
      gb = gc;
      if (side == -1) ga *= 0.5;
      side = -1;
    } else {
      a = c;
      ga = gc;
      if (side == 1) gb *= 0.5;
      side = 1;
    }
  }
  tEvent = b;
  return "";
}

// The first event over the last step (a sign change, or g landing exactly on zero from a
// non-zero start): its index and time, -1 when none fired; failed says why locating failed.
int PeceRun::firstEvent(const State& now, double& tEvent, std::string& failed) {
  const auto& evs = run_.events();
  int fired = -1;
  tEvent = now.t;
  gNow_.resize(evs.size());
  eventValues(now, gNow_);
  for (std::size_t e = 0; e < evs.size(); ++e) {
    const double g1 = gNow_[e];
    if (gPrev_[e] == 0 || (g1 != 0 && (gPrev_[e] < 0) == (g1 < 0))) continue;
    double te = now.t;
    if (failed = locateEvent(e, now, g1, te); !failed.empty()) return -1;
    if (fired < 0 || te < tEvent) {
      fired = static_cast<int>(e);
      tEvent = te;
    }
  }
  return fired;
}

// Outputs up to tUpTo (an event or the step's end tn), interpolated: "" or why the run stops.
std::string PeceRun::writeOutputsUpTo(double tUpTo, double tn, const State& now, OutputSink* sink) {
  OutputSchedule& schedule = *schedule_;
  while (!schedule.done() && schedule.next() <= tUpTo) {
    State out = now;
    const double to = schedule.next();
    if (to == tn) out = now;
    else if (!stateAt(to, out)) return part_.diagnose(to, q_, "no consistent output state");
    if (!run_.write(out, sink)) return run_.violated();
    schedule.advance();
  }
  return "";
}

// Handles event e at tEvent and restarts there: "" or why the run stops.
std::string PeceRun::handleEvent(std::size_t e, double tEvent, const State& now) {
  EventFunction& event = *run_.events()[e];
  State ev = now;
  if (tEvent != now.t && !stateAt(tEvent, ev))
    return part_.diagnose(tEvent, q_, "no consistent state at event '" + event.name() + "'");
  ++st_.events;
  run_.result().events.push_back({event.name(), tEvent});
  event.handle(ev);
  state_ = ev;
  sys_.setModes(state_.modes);
  rejectedBefore_ += stepper_.rejections();
  try {
    solveVelocities(model_, state_, sys_.workspace());
    start();
  } catch (const AnalysisError& err) {
    return err.what();
  }
  resetEventValues();
  return "";
}

RunResult PeceRun::run(double outputInterval, OutputSink* sink) {
  // Consistent initial conditions from the assembly and velocity analyses.
  try {
    const AssemblyResult assembly = assemblePositions(model_, state_, sys_.workspace());
    if (const std::string w = assemblyWarning(assembly); !w.empty()) run_.result().warn(atTime(state_.t) + w);
    solveVelocities(model_, state_, sys_.workspace());
  } catch (const AnalysisError& e) {
    return run_.finish(atTime(state_.t) + e.what());
  }
  try {
    start();
  } catch (const AnalysisError& e) {
    return run_.finish(e.what());
  }
  if (!run_.write(state_, sink)) return run_.finish(run_.violated());
  if (const std::string bad = run_.checkRequest(tEnd_, outputInterval); !bad.empty()) return run_.finish(bad);
  schedule_ = std::make_unique<OutputSchedule>(state_.t, tEnd_, outputInterval);
  const auto& evs = run_.events();
  gPrev_.assign(evs.size(), 0.0);
  resetEventValues();
  while (state_.t < tEnd_) {
    if (st_.steps >= opt_.maxSteps) return run_.finish(atTime(state_.t) + "the step limit was reached");
    if (const std::string stalled = run_.watchdog().check(state_.t, st_.steps + st_.events); !stalled.empty())
      return run_.finish(part_.diagnose(state_.t, state_.q, stalled + (lastFailure_.empty() ? "" : " (last evaluation failure: " + lastFailure_ + ")")));
    // Stop at the inputs' features (restarting there) and keep the step short inside them.
    const double tStop = std::min(tEnd_, run_.inputs().nextStop(state_.t));
    stepper_.setMaxStep(run_.inputs().maxStepAt(state_.t));
    AdamsStepper::Status status;
    lastFailure_.clear();
    try {
      status = stepper_.step(rhs_, tStop);
    } catch (const NonFiniteError& e) {
      st_.rejectedSteps = rejectedBefore_ + stepper_.rejections();
      return run_.finish(atTime(stepper_.t()) + e.what());
    }
    if (status != AdamsStepper::Status::Ok) {
      bool goOn = false;
      const std::string failed = stepFailed(status, goOn);
      if (!failed.empty()) return run_.finish(failed);
      continue;  // goOn: restarted with the new rows
    }
    const State& now = acceptStep();
    double tEvent = now.t;
    std::string failed;
    const int fired = firstEvent(now, tEvent, failed);
    if (!failed.empty()) return run_.finish(failed);
    if (failed = writeOutputsUpTo(fired >= 0 ? tEvent : now.t, now.t, now, sink); !failed.empty()) return run_.finish(failed);
    if (fired >= 0) {
      if (failed = handleEvent(static_cast<std::size_t>(fired), tEvent, now); !failed.empty()) return run_.finish(failed);
      continue;
    }
    state_ = now;
    if (!run_.track(state_)) return run_.finish(run_.violated());
    if (now.t == tStop && tStop < tEnd_) {
      // An input's feature begins or ends: restart there (low order, a fresh step) so the
      // history of the smooth part before it does not carry over.
      if (failed = restart(); !failed.empty()) return run_.finish(failed);
      continue;
    }
    if (failed = rowsAndPartition(); !failed.empty()) return run_.finish(failed);
  }
  st_.rejectedSteps = rejectedBefore_ + stepper_.rejections();
  return run_.finish("");
}

}  // namespace

RunResult PeceIntegrator::run(DynamicSystem& sys, State& state, double tEnd, double outputInterval, OutputSink* sink,
                              const std::vector<EventFunction*>& events) {
  PeceRun pece(opt_, sys, state, tEnd, events);
  return pece.run(outputInterval, sink);
}

}  // namespace odyn
