#include "odyn/integrators/IdaIntegrator.h"

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <sstream>

#include "odyn/core/Error.h"
#include "odyn/integrators/PeceIntegrator.h"
#include "odyn/system/DaeSystem.h"
#include "odyn/system/KinematicAnalysis.h"

namespace odyn {

namespace {

// Steps per IDASolve call before control returns to the watchdog.
constexpr long kStepChunk = 500;

// After a pass through a singular configuration IDA resumes once a fresh choice of rows has
// no row less independent of the others than this (diagnoseSingularity reports below 1e-2).
constexpr double kResumeIndependence = 3e-2;
// IDA failing (or stalling) where a row's independence is below this is taken to be near a
// singular configuration, and the pose is passed by PECE.
constexpr double kPassIndependence = 1e-1;
// Passes that IDA may need in a row (it failed again right where the last one ended) before
// the run stops: beyond that the model is not passing one pose but stuck at it.
constexpr int kMaxBridgesInARow = 20;
// How many of the last written states a pass may start from.
constexpr std::size_t kPassStartCandidates = 16;

// RAII owners of the SUNDIALS objects; every return code is checked by name.
struct Sundials {
  SUNContext ctx = nullptr;
  N_Vector yy = nullptr, yp = nullptr, id = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  void* mem = nullptr;
  ~Sundials() {
    if (mem) IDAFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (yy) N_VDestroy(yy);
    if (yp) N_VDestroy(yp);
    if (id) N_VDestroy(id);
    if (ctx) SUNContext_Free(&ctx);
  }
};

// IDAGetReturnFlagName returns a malloc'ed string that the caller frees.
std::string flagName(int flag) {
  char* s = IDAGetReturnFlagName(flag);
  std::string out = s ? s : "unknown flag";
  std::free(s);
  return out;
}

void check(int flag, const char* fn) {
  if (flag < 0) throw AnalysisError(std::string(fn) + " failed: " + flagName(flag));
}

// IDA's own diagnostics go into the failure message rather than to stderr.
void errorHandler(int, const char*, const char* function, char* msg, void* user) {
  *static_cast<std::string*>(user) = std::string(function) + ": " + msg;
}
template <class T>
T* checkPtr(T* p, const char* fn) {
  if (!p) throw AnalysisError(std::string(fn) + " returned no object");
  return p;
}

// What the SUNDIALS callbacks need: the DAE, the events, and an exception caught in one.
struct Callbacks {
  DaeSystem& dae;
  DynamicSystem& sys;
  const std::vector<EventFunction*>& events;
  State probe;
  std::exception_ptr error;  ///< an unexpected exception caught in a callback

  void roots(double t, const double* y, double* g) {
    dae.stateOf(t, y, probe);
    sys.violations(t, probe.q, probe.v);  // kinematics of the probe into the workspace
    for (std::size_t e = 0; e < events.size(); ++e) g[e] = events[e]->value(probe, sys);
  }
  // The DAE's CSC Jacobian into IDA's sparse matrix.
  void sparseJacobian(double t, double cj, const double* y, const double* yp, const double* F, SUNMatrix A) {
    const CscPattern& p = dae.pattern();
    std::copy(p.colPtr.begin(), p.colPtr.end(), SUNSparseMatrix_IndexPointers(A));
    std::copy(p.rowIdx.begin(), p.rowIdx.end(), SUNSparseMatrix_IndexValues(A));
    dae.jacobian(t, cj, y, yp, F, SUNSparseMatrix_Data(A));
  }
};

// No exception crosses a SUNDIALS callback: analysis failures ask IDA to retry with a
// smaller step (> 0); anything else aborts (< 0) and is kept to be reported after IDASolve.
int resFn(sunrealtype t, N_Vector yy, N_Vector yp, N_Vector rr, void* user) {
  Callbacks* cb = static_cast<Callbacks*>(user);
  try {
    cb->dae.residual(t, N_VGetArrayPointer(yy), N_VGetArrayPointer(yp), N_VGetArrayPointer(rr));
    return 0;
  } catch (const NonFiniteError&) {
    cb->error = std::current_exception();  // bad data, not a step too large: stop
    return -1;
  } catch (const AnalysisError&) {
    return 1;
  } catch (...) {
    cb->error = std::current_exception();
    return -1;
  }
}

int rootFn(sunrealtype t, N_Vector yy, N_Vector, sunrealtype* g, void* user) {
  Callbacks* cb = static_cast<Callbacks*>(user);
  try {
    cb->roots(t, N_VGetArrayPointer(yy), g);
    return 0;
  } catch (...) {
    cb->error = std::current_exception();
    return -1;
  }
}

int jacFn(sunrealtype t, sunrealtype cj, N_Vector yy, N_Vector yp, N_Vector rr, SUNMatrix J, void* user,
          N_Vector, N_Vector, N_Vector) {
  try {
    static_cast<Callbacks*>(user)->sparseJacobian(t, cj, N_VGetArrayPointer(yy), N_VGetArrayPointer(yp), N_VGetArrayPointer(rr), J);
    return 0;
  } catch (const AnalysisError&) {
    return 1;
  } catch (...) {
    static_cast<Callbacks*>(user)->error = std::current_exception();
    return -1;
  }
}

}  // namespace

RunResult IdaIntegrator::run(DynamicSystem& sys, State& state, double tEnd, double outputInterval,
                             OutputSink* sink, const std::vector<EventFunction*>& events) {
  const auto wall0 = std::chrono::steady_clock::now();
  RunResult result;
  IntegratorStats& st = result.stats;
  const Model& model = sys.model();
  if (state.modes.empty()) state.modes = model.initialModes();
  sys.setModes(state.modes);
  std::vector<EventFunction*> allEvents = events;
  for (EventFunction* e : sys.elementEvents()) allEvents.push_back(e);
  if (state.z.size() != sys.nz()) state.z = model.initialPowertrainStates();
  if (model.numCoordinates() == 0 && sys.nz() == 0) {
    // Nothing to integrate (SUNDIALS cannot take an empty vector): the state is constant.
    if (sink) sink->output(state, sys);
    OutputSchedule schedule(state.t, tEnd, outputInterval);
    for (; !schedule.done(); schedule.advance()) {
      state.t = schedule.next();
      if (sink) sink->output(state, sys);
    }
    result.t = state.t;
    result.completed = true;
    result.message = "completed";
    result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return result;
  }
  DaeSystem dae(sys);
  Callbacks callbacks{dae, sys, allEvents, {}, nullptr};
  Sundials s;
  std::string idaMessage;
  long accSteps = 0, accRes = 0, accJac = 0, accSetups = 0, accFails = 0;

  IntegratorStats bridged;  // the steps of the passes through singular configurations (PECE)
  auto collect = [&]() {
    if (!s.mem) return;
    long v = 0, w = 0;
    IDAGetNumSteps(s.mem, &v);
    st.steps = accSteps + v + bridged.steps;
    IDAGetNumResEvals(s.mem, &v);
    IDAGetNumLinResEvals(s.mem, &w);
    st.functionEvaluations = accRes + v + w + bridged.functionEvaluations;
    IDAGetNumJacEvals(s.mem, &v);
    st.jacobianEvaluations = accJac + v + bridged.jacobianEvaluations;
    IDAGetNumLinSolvSetups(s.mem, &v);
    st.factorizations = accSetups + v + bridged.factorizations;
    IDAGetNumErrTestFails(s.mem, &v);
    IDAGetNumNonlinSolvConvFails(s.mem, &w);
    st.rejectedSteps = accFails + v + w + bridged.rejectedSteps;
    st.repartitions = bridged.repartitions;
  };
  const long singularBefore = sys.singularSolves();
  auto finish = [&](const std::string& message) {
    collect();
    result.t = state.t;
    result.stats.singularSolves = sys.singularSolves() - singularBefore;
    result.completed = message.empty();
    result.message = message.empty() ? "completed" : message;
    result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return result;
  };
  // Tracks the violations; a violation beyond the limit (a redundant row that is not, an
  // input the constraints cannot follow) is a failure: the message names the equations.
  std::string violated;
  const double violationLimit = opt_.violationLimit();
  auto track = [&](const State& x) {
    const auto [pv, vv] = sys.violations(x.t, x.q, x.v);
    st.maxPositionViolation = std::max(st.maxPositionViolation, pv);
    st.maxVelocityViolation = std::max(st.maxVelocityViolation, vv);
    if (!(pv <= violationLimit) && violated.empty())
      violated = atTime(x.t) + "the constraints are violated beyond " + std::to_string(violationLimit) + ": " +
                 sys.describeViolations(violationLimit);
    return violated.empty();
  };

  // Consistent y, yp at the current state (assembled, rows selected): eq. 7 gives vdot, lambda.
  auto consistent = [&]() { dae.consistentValues(state, N_VGetArrayPointer(s.yy), N_VGetArrayPointer(s.yp)); };


  // Builds (or rebuilds, after an event changed the row set) every SUNDIALS object.
  double restartStep = 0.0, tStop = tEnd, lastSwitchTime = -INFINITY, stepAfterBridge = 0.0;
  const InputSchedule inputs(model.inputFeatures(), opt_.maxStep);
  ProgressWatchdog watchdog(state.t, tEnd, opt_.maxWallSeconds, opt_.maxSteps);
  auto setup = [&]() {
    if (s.mem) {
      // Restart at the step size IDA had reached: from a tiny first step the index-2
      // iteration matrix is ill conditioned (cj ~ 1/h).
      sunrealtype h = 0;
      if (IDAGetLastStep(s.mem, &h) == IDA_SUCCESS && h > 0) restartStep = 0.1 * h;
      // After a pass through a singular configuration IDA's last step is the tiny one it
      // failed with: start from the steps the pass took instead.
      if (stepAfterBridge > 0) restartStep = stepAfterBridge;
      stepAfterBridge = 0;
      collect();
      accSteps = st.steps - bridged.steps; accRes = st.functionEvaluations - bridged.functionEvaluations;
      accJac = st.jacobianEvaluations - bridged.jacobianEvaluations;
      accSetups = st.factorizations - bridged.factorizations; accFails = st.rejectedSteps - bridged.rejectedSteps;
      IDAFree(&s.mem);
      SUNLinSolFree(s.LS);
      SUNMatDestroy(s.A);
      N_VDestroy(s.yy);
      N_VDestroy(s.yp);
      N_VDestroy(s.id);
      s.mem = nullptr; s.LS = nullptr; s.A = nullptr; s.yy = s.yp = s.id = nullptr;
    }
    if (!s.ctx) check(SUNContext_Create(nullptr, &s.ctx), "SUNContext_Create");
    // Assemble first: the active rows, and so every size, are those of the assembled pose.
    assemblePositions(model, state, sys.workspace());
    solveVelocities(model, state, sys.workspace());
    sys.selectIndependentRows(state.t, state.q);
    dae.layout();
    const int n = dae.size();
    s.yy = checkPtr(N_VNew_Serial(n, s.ctx), "N_VNew_Serial");
    s.yp = checkPtr(N_VNew_Serial(n, s.ctx), "N_VNew_Serial");
    s.id = checkPtr(N_VNew_Serial(n, s.ctx), "N_VNew_Serial");
    consistent();
    double* id = N_VGetArrayPointer(s.id);
    auto differential = [&](int k) { return dae.isDifferential(k); };
    for (int k = 0; k < n; ++k) id[k] = differential(k) ? 1.0 : 0.0;
    s.mem = checkPtr(IDACreate(s.ctx), "IDACreate");
    check(IDAInit(s.mem, resFn, state.t, s.yy, s.yp), "IDAInit");
    check(IDASetUserData(s.mem, &callbacks), "IDASetUserData");
    check(IDASetErrHandlerFn(s.mem, errorHandler, &idaMessage), "IDASetErrHandlerFn");
    // Algebraic variables are out of the error test; in the Newton convergence test they
    // get loose weights too, since index-2/3 multipliers carry errors of order 1/h that
    // would otherwise stall the corrector at small steps.
    {
      N_Vector atol = checkPtr(N_VNew_Serial(n, s.ctx), "N_VNew_Serial");
      double* a = N_VGetArrayPointer(atol);
      // odyn's tolerances bound every component (max norm); IDA tests a weighted RMS norm.
      // max_i |e_i / w_i| <= sqrt(N) WRMS, so dividing by sqrt(N) keeps the same meaning.
      const double scale = 1.0 / std::sqrt(static_cast<double>(std::max(1, dae.nq() + dae.nv() + dae.nz())));
      for (int k = 0; k < n; ++k) a[k] = differential(k) ? opt_.atol * scale : opt_.algebraicAtol;
      const int flag = IDASVtolerances(s.mem, opt_.rtol * scale, atol);
      N_VDestroy(atol);
      check(flag, "IDASVtolerances");
    }
    check(IDASetId(s.mem, s.id), "IDASetId");
    check(IDASetSuppressAlg(s.mem, SUNTRUE), "IDASetSuppressAlg");
    // IDA returns every kStepChunk steps (IDA_TOO_MUCH_WORK), so the watchdog sees a run
    // that no longer advances.
    check(IDASetMaxNumSteps(s.mem, std::min<long>(opt_.maxSteps, kStepChunk)), "IDASetMaxNumSteps");
    if (const double hmax = inputs.maxStepAt(state.t); std::isfinite(hmax)) check(IDASetMaxStep(s.mem, hmax), "IDASetMaxStep");
    if (restartStep > 0) check(IDASetInitStep(s.mem, std::min(restartStep, inputs.maxStepAt(state.t))), "IDASetInitStep");
    else if (opt_.initialStep > 0) check(IDASetInitStep(s.mem, opt_.initialStep), "IDASetInitStep");
    tStop = std::min(tEnd, inputs.nextStop(state.t));
    check(IDASetStopTime(s.mem, tStop), "IDASetStopTime");
    if (la_ == LinearAlgebra::Dense) {
      s.A = checkPtr(SUNDenseMatrix(n, n, s.ctx), "SUNDenseMatrix");
      s.LS = checkPtr(SUNLinSol_Dense(s.yy, s.A, s.ctx), "SUNLinSol_Dense");
      check(IDASetLinearSolver(s.mem, s.LS, s.A), "IDASetLinearSolver");
    } else {
      dae.buildPattern();
      s.A = checkPtr(SUNSparseMatrix(n, n, dae.pattern().nnz(), CSC_MAT, s.ctx), "SUNSparseMatrix");
      s.LS = checkPtr(SUNLinSol_KLU(s.yy, s.A, s.ctx), "SUNLinSol_KLU");
      check(IDASetLinearSolver(s.mem, s.LS, s.A), "IDASetLinearSolver");
      check(IDASetJacFn(s.mem, jacFn), "IDASetJacFn");
    }
    if (!allEvents.empty()) check(IDARootInit(s.mem, static_cast<int>(allEvents.size()), rootFn), "IDARootInit");
  };

  try {
    setup();
  } catch (const Error& e) {
    return finish(atTime(state.t) + e.what());
  }
  track(state);
  if (sink) sink->output(state, sys);
  if (!violated.empty()) return finish(violated);
  if (!(outputInterval > 0) || !(tEnd >= state.t))
    return finish(atTime(state.t) + "the output interval must be positive and the end time not before the start");
  OutputSchedule schedule(state.t, tEnd, outputInterval);
  // Outputs due at tret (an event or a feature boundary) get the state reached there;
  // false when a violation stopped the run.
  // The last states written, newest last: a pass through a singular configuration starts at
  // the newest one that is well conditioned, so PECE builds its history before the pose.
  std::deque<State> written{state};
  auto remember = [&]() {
    written.push_back(state);
    if (written.size() > kPassStartCandidates) written.pop_front();
  };
  auto outputsDueAt = [&](double tret) {
    while (!schedule.done() && schedule.next() <= tret + 1e-13 * std::max(1.0, std::abs(tret))) {
      track(state);
      if (sink) sink->output(state, sys);
      remember();
      if (!violated.empty()) return false;
      schedule.advance();
    }
    return true;
  };
  // Rebuilds IDA at the current state: "" or why it failed.
  auto restart = [&]() -> std::string {
    try {
      collect();
      setup();
    } catch (const Error& e) {
      return atTime(state.t) + e.what();
    }
    return "";
  };
  // A dead-centre position, where the full constraint Jacobian loses rank for an instant,
  // defeats IDA's Newton iteration (the multipliers are not determined there) but not
  // coordinate partitioning, whose independent coordinates stay defined and whose eq. 7 then
  // takes the minimum-norm multipliers. So PECE, at the same tolerances, carries the state
  // from a state written before the pose to the next output times until the rows are well
  // conditioned again; IDA restarts there. "" or why the pass failed.
  double lastBridgeEnd = -INFINITY;
  int bridgesInARow = 0;
  auto bridge = [&](const std::string& why) -> std::string {
    // From the newest written state that is well conditioned (the oldest kept if none is):
    // PECE tells the branches apart by its history, which a start at the pose would lack.
    state = written.front();
    for (auto it = written.rbegin(); it != written.rend(); ++it)
      if (sys.freshChoiceIndependence(it->t, it->q) > kResumeIndependence) {
        state = *it;
        break;
      }
    const double from = state.t;
    const long stepsBefore = bridged.steps;
    PeceIntegrator pece(opt_);
    while (!schedule.done()) {
      const double to = schedule.next();
      RunResult r = pece.run(sys, state, to, std::max(to - state.t, 1e-300), nullptr, events);
      sys.setModes(state.modes);
      for (const auto& e : r.events) result.events.push_back(e);
      for (const auto& w : r.warnings) result.warn(w);
      for (const auto& w : r.rowSwitches) result.switchedRows(w);
      bridged.steps += r.stats.steps;
      bridged.functionEvaluations += r.stats.functionEvaluations;
      bridged.jacobianEvaluations += r.stats.jacobianEvaluations;
      bridged.factorizations += r.stats.factorizations;
      bridged.rejectedSteps += r.stats.rejectedSteps;
      bridged.repartitions += r.stats.repartitions;
      st.events += r.stats.events;
      st.maxPositionViolation = std::max(st.maxPositionViolation, r.stats.maxPositionViolation);
      st.maxVelocityViolation = std::max(st.maxVelocityViolation, r.stats.maxVelocityViolation);
      if (!r.completed) return "passing a singular configuration from t = " + std::to_string(from) + " s: " + r.message;
      if (!outputsDueAt(state.t)) return violated;
      if (schedule.done() || sys.freshChoiceIndependence(state.t, state.q) > kResumeIndependence) break;
    }
    std::ostringstream os;
    os.precision(10);
    os << "at t = " << from << " s: singular configuration (" << why << "), passed by coordinate partitioning (PECE) to t = "
       << state.t << " s";
    result.switchedRows(os.str());
    lastBridgeEnd = state.t;
    if (bridged.steps > stepsBefore) stepAfterBridge = 0.1 * (state.t - from) / static_cast<double>(bridged.steps - stepsBefore);
    return schedule.done() ? "" : restart();
  };
  while (!schedule.done()) {
    const double tout = schedule.next();
    double tret = state.t;
    const int flag = IDASolve(s.mem, tout, &tret, s.yy, s.yp, IDA_NORMAL);
    if (flag == IDA_TOO_MUCH_WORK) {
      // A chunk of steps done: go on unless the run stalls, runs out of time or of steps.
      dae.stateOf(tret, N_VGetArrayPointer(s.yy), state);
      long nst = 0;
      IDAGetNumSteps(s.mem, &nst);
      const long steps = accSteps + nst;
      if (const std::string stalled = watchdog.check(tret, steps + st.events); !stalled.empty()) {
        const std::string sing = sys.diagnoseSingularity(state.t, state.q);
        if (tret > lastBridgeEnd && sys.freshChoiceIndependence(state.t, state.q) < kPassIndependence) {
          if (const std::string failed = bridge("IDA made no progress"); !failed.empty()) return finish(failed);
          continue;
        }
        return finish(atTime(tret) + stalled + (sing.empty() ? "" : "; " + sing));
      }
      if (steps >= opt_.maxSteps) return finish(atTime(tret) + "the step limit was reached");
      continue;
    }
    if (flag < 0 && !callbacks.error) {
      // The kept rows may have become dependent while the full Jacobian kept its rank (an
      // overconstrained loop that moves): choose them anew at the last point reached and go
      // on, unless that changes nothing or keeps failing at the same time.
      State last = state;
      dae.stateOf(tret, N_VGetArrayPointer(s.yy), last);
      std::string dropped;
      if (tret > lastSwitchTime && sys.reselectRows(last.t, last.q, &dropped)) {
        lastSwitchTime = tret;
        result.switchedRows(atTime(tret) + "redundant rows chosen anew after " + flagName(flag) + ", dropped: " + dropped);
        state = last;
        if (const std::string failed = restart(); !failed.empty()) return finish(failed);
        continue;
      }
      // IDA fails near the pose (or could not start again right after a pass): pass it.
      long stepsSinceStart = 0;
      IDAGetNumSteps(s.mem, &stepsSinceStart);
      const bool atResume = lastBridgeEnd == written.back().t && stepsSinceStart == 0;
      if ((atResume || sys.freshChoiceIndependence(last.t, last.q) < kPassIndependence) && bridgesInARow < kMaxBridgesInARow) {
        bridgesInARow = atResume ? bridgesInARow + 1 : 0;
        if (const std::string failed = bridge(flagName(flag)); !failed.empty()) return finish(failed);
        continue;
      }
    }
    if (flag < 0) {
      std::string why = flagName(flag);
      if (!idaMessage.empty()) why += " (" + idaMessage + ")";
      if (callbacks.error) {
        try {
          std::rethrow_exception(callbacks.error);
        } catch (const std::exception& e) {
          why += std::string(" (") + e.what() + ")";
        }
      }
      // On failure IDA returns the last point it reached; diagnose there.
      dae.stateOf(tret, N_VGetArrayPointer(s.yy), state);
      const std::string sing = sys.diagnoseSingularity(state.t, state.q);
      if (!sing.empty()) why += "; " + sing;
      return finish(atTime(state.t) + "IDASolve failed: " + why);
    }
    dae.stateOf(tret, N_VGetArrayPointer(s.yy), state);
    {
      long nst = 0;
      IDAGetNumSteps(s.mem, &nst);
      if (const std::string stalled = watchdog.check(tret, accSteps + nst + st.events); !stalled.empty())
        return finish(atTime(tret) + stalled);
    }
    if (flag == IDA_TSTOP_RETURN && tret < tEnd) {
      // An input's feature begins or ends: outputs due now, then a fresh start there.
      if (!outputsDueAt(tret)) return finish(violated);
      if (const std::string failed = restart(); !failed.empty()) return finish(failed);
      continue;
    }
    if (flag == IDA_ROOT_RETURN) {
      // Outputs due at the event instant get the state before the handler (as PECE does);
      // IDA could not be asked for them after re-initialising there.
      if (!outputsDueAt(tret)) return finish(violated);
      std::vector<int> which(allEvents.size(), 0);
      IDAGetRootInfo(s.mem, which.data());
      for (std::size_t e = 0; e < allEvents.size(); ++e) {
        if (!which[e]) continue;
        ++st.events;
        result.events.push_back({allEvents[e]->name(), tret});
        allEvents[e]->handle(state);
      }
      sys.setModes(state.modes);
      // A later pass must not start before the event (it would handle it again).
      written.assign(1, state);
      // The handler may change modes, velocities or the active rows: re-initialise.
      if (const std::string failed = restart(); !failed.empty()) return finish(failed);
      continue;
    }
    track(state);
    if (sink) sink->output(state, sys);
    remember();
    if (!violated.empty()) return finish(violated);
    schedule.advance();
  }
  return finish("");
}

}  // namespace odyn
