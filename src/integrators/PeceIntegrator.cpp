#include "odyn/integrators/PeceIntegrator.h"

#include <Eigen/LU>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "odyn/core/Error.h"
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

// Generalized coordinate partitioning. The Adams history is kept for all of y = [q; qdot],
// but only the independent components w, wdot are error-controlled and taken as
// integrated; the dependent ones are recomputed from the constraints at every evaluation,
// the integrated values serving as Newton's starting guess. A re-partition then only
// changes the error mask and the projection, so the integrator keeps its order and step
// (DADS restarts at order 1 instead).
class Partition {
 public:
  Partition(DynamicSystem& sys, IntegratorStats& stats) : sys_(sys), stats_(stats) {}

  // Splits q at (t, q) by full-pivot LU of the r-p Jacobian.
  void choose(double t, const Vec& q) {
    if (q.size() == 0) {  // a powertrain-only model: nothing to partition
      dep_.clear();
      independent_.clear();
      return;
    }
    sys_.positionConstraints(t, q, g_, &G_);
    Eigen::FullPivLU<Mat> lu(G_);
    const int r = static_cast<int>(G_.rows()), n = static_cast<int>(G_.cols());
    if (lu.rank() < r) throw AnalysisError(diagnose(t, q, "the constraint Jacobian is rank deficient"));
    const auto& P = lu.permutationQ().indices();
    dep_.assign(P.data(), P.data() + r);
    independent_.assign(static_cast<std::size_t>(n), 1);
    for (int j : dep_) independent_[static_cast<std::size_t>(j)] = 0;
    GD_.resize(r, r);
    needRepartition_ = false;
    detMax_ = -1;  // set by the first check
    stepsSinceCheck_ = 0;
  }

  // Error mask over y = [q; qdot; z]: the independent coordinates and every powertrain state.
  std::vector<char> errorMask(int nz) const {
    std::vector<char> m(independent_);
    m.insert(m.end(), independent_.begin(), independent_.end());
    m.insert(m.end(), static_cast<std::size_t>(nz), 1);
    return m;
  }

  // Projects y = [q; qdot] onto the constraints: u by Newton with w fixed, udot from the
  // velocity equations. Returns false when Newton fails or the dependent block is singular.
  // A probe (an output or event point) leaves the partition's decisions alone: output must
  // never change the integration.
  bool project(double t, const Vec& y, Vec& q, Vec& qd, bool probe = false) {
    const int n = static_cast<int>(independent_.size()), r = static_cast<int>(dep_.size());
    q = y.head(n);
    qd = y.segment(n, n);
    if (n == 0) return true;
    for (int it = 0;; ++it) {
      sys_.positionConstraints(t, q, g_, &G_);
      const double res = g_.size() ? g_.cwiseAbs().maxCoeff() : 0.0;
      for (int j = 0; j < r; ++j) GD_.col(j) = G_.col(dep_[static_cast<std::size_t>(j)]);
      lu_.compute(GD_);
      ++stats_.factorizations;
      rcond_ = lu_.rcond();
      if (!(rcond_ > 1e-13)) return false;
      if (res < PeceIntegrator::kPositionTolerance) break;
      if (it >= 10) return false;
      if (it >= 5 && !probe) needRepartition_ = true;
      const Vec du = lu_.solve(-g_);
      for (int j = 0; j < r; ++j) q[dep_[static_cast<std::size_t>(j)]] += du[j];
    }
    sys_.velocityRhs(t, q, rhs_);
    for (int j = 0; j < n; ++j)
      if (independent_[static_cast<std::size_t>(j)]) rhs_ -= G_.col(j) * qd[j];
    const Vec ud = lu_.solve(rhs_);
    for (int j = 0; j < r; ++j) qd[dep_[static_cast<std::size_t>(j)]] = ud[j];
    return true;
  }

  // After a projection: is the dependent block still well conditioned? Compares |det G_u|
  // with that of the block a fresh full-pivot LU would choose (row scaling cancels in the
  // ratio); below 0.3 the integration error in w would be amplified more than threefold.
  // The full-pivot LU costs more than the step, so it runs only when |det G_u| has fallen
  // below 0.6 of its running maximum since the last choice, or every 50 steps. The running
  // maximum, not the value at the choice, is the scale-free baseline: a choice made near a
  // singular pose has a tiny |det G_u| there, and a gate against that value never fired
  // while the independent coordinate ran through its turning point (issue 10).
  void checkConditioning() {
    if (dep_.empty()) return;
    const double det = std::abs(lu_.determinant());
    detMax_ = std::max(detMax_, det);
    if (det > 0.6 * detMax_ && ++stepsSinceCheck_ < 50) return;
    stepsSinceCheck_ = 0;
    Eigen::FullPivLU<Mat> full(G_);
    const int r = static_cast<int>(dep_.size());
    Mat fresh(r, r);
    for (int j = 0; j < r; ++j) fresh.col(j) = G_.col(full.permutationQ().indices()[j]);
    const double best = std::abs(Eigen::PartialPivLU<Mat>(fresh).determinant());
    // Once below 0.6 of its value at the choice, the block is checked every step until the
    // next re-partition (as before the gate); re-basing the threshold on each passing check
    // would let |det G_u| drift down step by step and delay the re-partition (the A01
    // pendulum's error then grows from 1.7e-8 to 1.4e-7).
    if (det < 0.3 * best) needRepartition_ = true;
  }
  bool needRepartition() const { return needRepartition_; }
  /// Reciprocal condition estimate of the dependent block at the last projection.
  double lastRcond() const { return rcond_; }

  // The failure message: what happened, and the equation behind a singular Jacobian.
  std::string diagnose(double t, const Vec& q, const std::string& what) {
    const std::string sing = sys_.diagnoseSingularity(t, q);
    return atTime(t) + what + (sing.empty() ? "" : "; " + sing);
  }

 private:
  DynamicSystem& sys_;
  IntegratorStats& stats_;
  std::vector<int> dep_;
  std::vector<char> independent_;
  Vec g_, rhs_;
  Mat G_, GD_;
  Eigen::PartialPivLU<Mat> lu_;
  double detMax_ = -1;
  double rcond_ = 1;
  int stepsSinceCheck_ = 0;
  bool needRepartition_ = false;
};

}  // namespace

RunResult PeceIntegrator::run(DynamicSystem& sys, State& state, double tEnd,
                              double outputInterval, OutputSink* sink,
                              const std::vector<EventFunction*>& events) {
  const auto wall0 = std::chrono::steady_clock::now();
  RunResult result;
  IntegratorStats& st = result.stats;
  const Model& model = sys.model();
  const int nq = model.numCoordinates();
  if (state.modes.empty()) state.modes = model.initialModes();
  sys.setModes(state.modes);

  const long singularBefore = sys.singularSolves();
  auto finish = [&](const std::string& message) {
    result.t = state.t;
    result.stats.singularSolves = sys.singularSolves() - singularBefore;
    result.completed = message.empty();
    result.message = message.empty() ? "completed" : message;
    result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return result;
  };

  // Consistent initial conditions from the assembly and velocity analyses.
  try {
    assemblePositions(model, state, sys.workspace());
    solveVelocities(model, state, sys.workspace());
  } catch (const AnalysisError& e) {
    return finish(atTime(state.t) + e.what());
  }

  const int nz = sys.nz();
  if (state.z.size() != nz) state.z = model.initialPowertrainStates();
  Partition part(sys, st);
  Vec q(nq), qd(nq), z(nz), v, vdot, lambda, qdd, zdot, lambdaPt;
  // f(t, y) for y = [q; qdot; z]: project onto the constraints, solve eq. 7 and eq. 8, map
  // to r-p accelerations.
  std::string lastFailure;  // why the last evaluation failed, for the final message
  AdamsStepper::Rhs rhs = [&](double t, const Vec& y, Vec& f) -> bool {
    ++st.functionEvaluations;
    if (!y.allFinite()) {
      lastFailure = "the integrated state is not finite";
      return false;
    }
    if (!part.project(t, y, q, qd)) {
      lastFailure = "the dependent coordinates could not be recovered";
      return false;
    }
    z = y.tail(nz);
    try {
      sys.vFromQdot(q, qd, v);
      if (nz > 0) sys.projectPowertrain(t, q, v, z);
      sys.rates(t, q, v, z, vdot, lambda, zdot, lambdaPt);
    } catch (const NonFiniteError&) {
      throw;  // bad data: no smaller step helps
    } catch (const AnalysisError& e) {
      lastFailure = e.what();
      return false;
    }
    f.resize(2 * nq + nz);
    if (nq > 0) {
      sys.qddotFromVdot(q, v, vdot, qdd);
      f.head(nq) = qd;
      f.segment(nq, nq) = qdd;
    }
    if (nz > 0) f.tail(nz) = zdot;
    return true;
  };
  AdamsStepper stepper(AdamsStepper::Options{opt_.rtol, opt_.atol, opt_.maxStep, AdamsStepper::kMaxOrder});
  // The error estimate covers the independent coordinates only. The final projection of a
  // step shows the dependent ones' error: how far it moved them from their integrated
  // values. Near a singular pose the dependent block amplifies every error in w, and a step
  // that moved them by more than the tolerance allows is retried smaller (issue 10).
  // What the projection can resolve sets a floor: the Newton tolerance and the rounding of
  // the dependent solve, both amplified by 1/rcond of the dependent block.
  stepper.setAcceptanceCheck([&](const Vec& yc) {
    if (nq == 0) return 0.0;
    const double amplification = 1.0 / std::max(part.lastRcond(), 1e-300);
    // Rounding is norm-wise: a component's floor scales with the largest of its kind.
    const double scaleQ = yc.head(nq).cwiseAbs().maxCoeff(), scaleV = yc.segment(nq, nq).cwiseAbs().maxCoeff();
    double worst = 0;
    for (int i = 0; i < 2 * nq; ++i) {
      const double projected = i < nq ? q[i] : qd[i - nq];
      const double floor = (kPositionTolerance + 10 * kEps * (1 + (i < nq ? scaleQ : scaleV))) * amplification;
      const double allowed = opt_.rtol * std::abs(yc[i]) + opt_.atol + floor;
      const double r = std::abs(projected - yc[i]) / allowed;
      if (!(r <= worst)) worst = r;
    }
    return worst / kDependentAllowance;
  });
  Vec y(2 * nq + nz), f;
  std::vector<EventFunction*> allEvents = events;
  for (EventFunction* e : sys.elementEvents()) allEvents.push_back(e);

  // (Re)starts at the current state: after the start and after every event.
  const InputSchedule inputs(model.inputFeatures(), opt_.maxStep);
  ProgressWatchdog watchdog(state.t, tEnd, opt_.maxWallSeconds, opt_.maxSteps);
  auto start = [&]() {
    stepper.setMaxStep(inputs.maxStepAt(state.t));
    sys.selectIndependentRows(state.t, state.q);
    part.choose(state.t, state.q);
    stepper.setErrorMask(part.errorMask(nz));
    if (nz > 0) sys.projectPowertrain(state.t, state.q, state.v, state.z);
    y.head(nq) = state.q;
    Vec qd0;
    sys.qdotFromV(state.q, state.v, qd0);
    y.segment(nq, nq) = qd0;
    y.tail(nz) = state.z;
    if (!rhs(state.t, y, f)) throw AnalysisError(atTime(state.t) + "cannot evaluate the initial accelerations");
    if (!stepper.start(state.t, y, f, opt_.initialStep, rhs))
      throw AnalysisError(atTime(state.t) + "the starting step could not be evaluated");
  };
  // The consistent state at t inside the last step (for outputs and events).
  auto stateAt = [&](double t, State& s) -> bool {
    Vec yy;
    stepper.interpolate(t, yy);
    if (!part.project(t, yy, q, qd, /*probe=*/true)) return false;
    s.t = t;
    s.q = q;
    sys.vFromQdot(q, qd, s.v);
    s.modes = state.modes;
    s.z = yy.tail(nz);
    if (nz > 0) sys.projectPowertrain(t, s.q, s.v, s.z);
    return true;
  };
  // Tracks the violations; a violation beyond the limit (a redundant row that is not, an
  // input the constraints cannot follow) is a failure: the message names the equations.
  std::string violated;
  const double violationLimit = opt_.violationLimit();
  auto track = [&](const State& s) {
    const auto [pv, vv] = sys.violations(s.t, s.q, s.v);
    st.maxPositionViolation = std::max(st.maxPositionViolation, pv);
    st.maxVelocityViolation = std::max(st.maxVelocityViolation, vv);
    if (!(pv <= violationLimit) && violated.empty())
      violated = atTime(s.t) + "the constraints are violated beyond " + std::to_string(violationLimit) + ": " +
                 sys.describeViolations(violationLimit);
    return violated.empty();
  };
  auto eventValue = [&](EventFunction& e, const State& s) {
    sys.violations(s.t, s.q, s.v);  // leaves the kinematics of s in the workspace
    return e.value(s, sys);
  };

  try {
    start();
  } catch (const AnalysisError& e) {
    return finish(e.what());
  }
  track(state);
  if (sink) sink->output(state, sys);
  if (!violated.empty()) return finish(violated);
  if (!(outputInterval > 0) || !(tEnd >= state.t))
    return finish(atTime(state.t) + "the output interval must be positive and the end time not before the start");
  OutputSchedule schedule(state.t, tEnd, outputInterval);
  const std::vector<EventFunction*>& evs = allEvents;
  std::vector<double> gPrev(evs.size());
  for (std::size_t e = 0; e < evs.size(); ++e) gPrev[e] = eventValue(*evs[e], state);
  long rejectedBefore = 0, overridesSeen = 0;
  double lastSwitchTime = -INFINITY;
  // A restart at the current state (new rows, an input's feature): "" or why it failed.
  auto restart = [&]() -> std::string {
    try {
      start();
    } catch (const AnalysisError& e) {
      return e.what();
    }
    for (std::size_t e = 0; e < evs.size(); ++e) gPrev[e] = eventValue(*evs[e], state);
    return "";
  };

  while (state.t < tEnd) {
    if (st.steps >= opt_.maxSteps) return finish(atTime(state.t) + "the step limit was reached");
    if (const std::string stalled = watchdog.check(state.t, st.steps + st.events); !stalled.empty())
      return finish(part.diagnose(state.t, state.q, stalled + (lastFailure.empty() ? "" : " (last evaluation failure: " + lastFailure + ")")));
    // Stop at the inputs' features (restarting there) and keep the step short inside them.
    const double tStop = std::min(tEnd, inputs.nextStop(state.t));
    stepper.setMaxStep(inputs.maxStepAt(state.t));
    AdamsStepper::Status status;
    lastFailure.clear();
    try {
      status = stepper.step(rhs, tStop);
    } catch (const NonFiniteError& e) {
      st.rejectedSteps = rejectedBefore + stepper.rejections();
      return finish(atTime(stepper.t()) + e.what());
    }
    if (status != AdamsStepper::Status::Ok) {
      // The kept rows may have become dependent while the full Jacobian kept its rank (an
      // overconstrained loop that moves): choose them anew at the last accepted point and
      // go on, once per point, if that gives a clearly better-conditioned set.
      std::string dropped;
      if (state.t > lastSwitchTime && sys.reselectRows(state.t, state.q, &dropped)) {
        lastSwitchTime = state.t;
        result.switchedRows(atTime(state.t) + "redundant rows chosen anew after a failed step, dropped: " + dropped);
        if (const std::string failed = restart(); !failed.empty()) return finish(failed);
        continue;
      }
      st.rejectedSteps = rejectedBefore + stepper.rejections();
      const std::string why = status == AdamsStepper::Status::StepSizeUnderflow
                                  ? "the step size fell below the time resolution" +
                                        (lastFailure.empty() ? std::string() : " (last evaluation failure: " + lastFailure + ")")
                                  : "no step size gave an evaluable state (last: " + lastFailure + ")";
      return finish(part.diagnose(state.t, state.q, why));
    }
    ++st.steps;
    const double tn = stepper.t();
    if (stepper.checkOverrides() > overridesSeen) {
      overridesSeen = stepper.checkOverrides();
      result.warn(atTime(tn) + "the projection moved the dependent coordinates by more than the tolerance even at a "
                  "reduced step (rcond of the dependent block " + std::to_string(part.lastRcond()) +
                  "): near a singular configuration, accuracy there is not guaranteed");
    }
    // The stepper's final E projected the accepted point into q, qd: keep that, and check
    // the partition's conditioning there.
    part.checkConditioning();
    y.head(nq) = q;
    y.segment(nq, nq) = qd;
    y.tail(nz) = z;
    stepper.replaceCurrent(y);
    State now = state;
    now.t = tn;
    now.q = q;
    now.z = z;
    sys.vFromQdot(q, qd, now.v);

    // Events: sign changes over the step, located by Illinois on the dense output.
    int fired = -1;
    double tEvent = tn;
    for (std::size_t e = 0; e < evs.size(); ++e) {
      const double g1 = eventValue(*evs[e], now);
      // A crossing: the sign changes, or g lands exactly on zero (from a non-zero start).
      if (gPrev[e] == 0 || (g1 != 0 && (gPrev[e] < 0) == (g1 < 0))) continue;
      double a = stepper.tPrevious(), b = tn, ga = gPrev[e], gb = g1;
      int side = 0;
      State probe = now;
      for (int it = 0; it < 200 && b - a > opt_.eventTolerance; ++it) {
        double c = b - gb * (b - a) / (gb - ga);
        if (!(c > a && c < b)) c = 0.5 * (a + b);
        if (!stateAt(c, probe)) return finish(part.diagnose(c, q, "no consistent state while locating event '" + evs[e]->name() + "'"));
        const double gc = eventValue(*evs[e], probe);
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
      if (fired < 0 || b < tEvent) {
        fired = static_cast<int>(e);
        tEvent = b;  // the first time past the crossing
      }
    }

    // Outputs up to the event or the step's end.
    const double tUpTo = fired >= 0 ? tEvent : tn;
    while (!schedule.done() && schedule.next() <= tUpTo) {
      State out = now;
      const double to = schedule.next();
      if (to == tn) out = now;
      else if (!stateAt(to, out)) return finish(part.diagnose(to, q, "no consistent output state"));
      track(out);
      if (sink) sink->output(out, sys);
      if (!violated.empty()) return finish(violated);
      schedule.advance();
    }

    if (fired >= 0) {
      State ev = now;
      if (tEvent != tn && !stateAt(tEvent, ev))
        return finish(part.diagnose(tEvent, q, "no consistent state at event '" + evs[static_cast<std::size_t>(fired)]->name() + "'"));
      ++st.events;
      result.events.push_back({evs[static_cast<std::size_t>(fired)]->name(), tEvent});
      evs[static_cast<std::size_t>(fired)]->handle(ev);
      state = ev;
      sys.setModes(state.modes);
      rejectedBefore += stepper.rejections();
      try {
        solveVelocities(model, state, sys.workspace());
        start();
      } catch (const AnalysisError& e) {
        return finish(e.what());
      }
      for (std::size_t e = 0; e < evs.size(); ++e) gPrev[e] = eventValue(*evs[e], state);
      continue;
    }
    state = now;
    if (!track(state)) return finish(violated);
    if (tn == tStop && tStop < tEnd) {
      // An input's feature begins or ends: restart there (low order, a fresh step) so the
      // history of the smooth part before it does not carry over.
      if (const std::string failed = restart(); !failed.empty()) return finish(failed);
      continue;
    }
    for (std::size_t e = 0; e < evs.size(); ++e) gPrev[e] = eventValue(*evs[e], state);
    if (part.needRepartition()) {
      ++st.repartitions;
      try {
        part.choose(state.t, state.q);
      } catch (const AnalysisError& e) {
        return finish(e.what());
      }
      stepper.setErrorMask(part.errorMask(nz));
    }
  }
  st.rejectedSteps = rejectedBefore + stepper.rejections();
  return finish("");
}

}  // namespace odyn
