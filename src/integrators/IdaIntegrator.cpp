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
#include <set>
#include <sstream>
#include <stdexcept>

#include "odyn/core/Error.h"
#include "odyn/integrators/PeceIntegrator.h"
#include "odyn/system/Evaluation.h"
#include "odyn/system/KinematicAnalysis.h"

namespace odyn {

namespace {

// Steps per IDASolve call before control returns to the watchdog.
constexpr long kStepChunk = 500;

// After a pass through a singular configuration IDA resumes once a fresh choice of rows has
// no row less independent of the others than this (diagnoseSingularity reports below 1e-2).
constexpr double kResumeIndependence = 3e-2;
// Passes that IDA may need in a row (it failed again right where the last one ended) before
// the run stops: beyond that the model is not passing one pose but stuck at it.
constexpr int kMaxBridgesInARow = 20;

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

// The DAE and everything its callbacks need.
class Dae {
 public:
  Dae(DynamicSystem& sys, DaeFormulation form, const std::vector<EventFunction*>& events)
      : sys_(sys), form_(form), events_(events) {}

  // Sizes and offsets; the powertrain rows active in the current modes.
  void layout() {
    nq_ = sys_.nq();
    nv_ = sys_.nv();
    nc_ = sys_.nc();
    nz_ = sys_.nz();
    oz_ = nq_ + nv_ + nc_ + (form_ == DaeFormulation::StabilizedIndex2 ? nc_ : 0);
    ptRows_.clear();
    if (nz_ > 0) {
      const Vec z0 = Vec::Zero(nz_);
      sys_.powertrain().linearize(0.0, z0, sys_.modes(), nullptr, lin_);
      for (int r = 0; r < static_cast<int>(lin_.active.size()); ++r)
        if (lin_.active[static_cast<std::size_t>(r)]) ptRows_.push_back(r);
    }
    n_ = oz_ + nz_ + static_cast<int>(ptRows_.size());
    qdot_.resize(nq_);
    tmp_.resize(nq_);
    Jv_.resize(nc_);
  }
  int size() const { return n_; }
  int nq() const { return nq_; }
  int nv() const { return nv_; }
  int nc() const { return nc_; }
  int nz() const { return nz_; }
  int zOffset() const { return oz_; }
  const std::vector<int>& ptRows() const { return ptRows_; }
  bool ggl() const { return form_ == DaeFormulation::StabilizedIndex2; }

  // F(t, y, yp).
  void residual(double t, const double* y, const double* yp, double* F) {
    if (nq_ > 0) {
      // Body kinematics first: coupling rows of the powertrain read them.
      qv_ = Eigen::Map<const Vec>(y, nq_);
      vv_ = Eigen::Map<const Vec>(y + nq_, nv_);
      updateKinematics(sys_.model(), qv_, vv_, sys_.workspace());
    }
    if (nz_ > 0) powertrainResidual(t, y, yp, F);
    if (nq_ == 0) return;
    const Eigen::Map<const Vec> q(y, nq_), v(y + nq_, nv_), lam(y + nq_ + nv_, nc_);
    const Eigen::Map<const Vec> qp(yp, nq_), vp(yp + nq_, nv_);
    Eigen::Map<Vec> Fq(F, nq_), Fv(F + nq_, nv_), Fc(F + nq_ + nv_, nc_);
    Workspace& ws = sys_.workspace();
    const Model& m = sys_.model();
    qv_ = q;
    vv_ = v;
    updateKinematics(m, qv_, vv_, ws);
    evaluateConstraints(m, t, ws);
    sys_.evaluateAppliedLoads(t, nz_ > 0 ? &zv_ : nullptr);
    sys_.qdotFromV(qv_, vv_, qdot_);
    Fq = qp - qdot_;
    // M vdot + Phi_q^T lambda - Q.
    for (const auto& b : m.bodies()) {
      if (b->isGround()) continue;
      const int o = b->velocityOffset();
      Fv.segment<3>(o) = b->mass() * vp.segment<3>(o);
      Fv.segment<3>(o + 3) = b->inertia() * vp.segment<3>(o + 3);
    }
    Fv -= ws.Q;
    tmpv_ = Fv;
    addJacobianTransposeTimes(m, ws, Vec(lam), tmpv_);
    if (nz_ > 0 && sys_.coupled()) {
      // Coupling rows' reactions R_q^T lambda_pt on the bodies (eq. 9).
      for (std::size_t a = 0; a < ptRows_.size(); ++a)
        if (lin_.coupled[static_cast<std::size_t>(ptRows_[a])])
          tmpv_ += lin_.RQ.row(ptRows_[a]).transpose() * y[oz_ + nz_ + static_cast<int>(a)];
    }
    Fv = tmpv_;
    if (ggl()) {
      const Eigen::Map<const Vec> mu(y + nq_ + nv_ + nc_, nc_);
      Eigen::Map<Vec> Fp(F + nq_ + nv_ + nc_, nc_);
      tmp_.setZero();
      sys_.addPositionJacobianTransposeTimes(qv_, Vec(mu), tmp_);
      Fq -= tmp_;
      jacobianTimes(m, ws, vv_, Jv_);
      for (int r = 0; r < ws.nu.size(); ++r) {
        const int ra = ws.reducedRow[static_cast<std::size_t>(r)];
        if (ra >= 0) {
          Fc[ra] = Jv_[ra] - ws.nu[r];
          Fp[ra] = ws.phi[r];
        }
      }
    } else {
      for (int r = 0; r < ws.phi.size(); ++r) {
        const int ra = ws.reducedRow[static_cast<std::size_t>(r)];
        if (ra >= 0) Fc[ra] = ws.phi[r];
      }
    }
  }

  // Powertrain rows: M zdot + R^T lambda_pt - f (speeds), zdot - f (first-order states),
  // and the active rows' values (index 2 in lambda_pt).
  void powertrainResidual(double t, const double* y, const double* yp, double* F) {
    zv_ = Eigen::Map<const Vec>(y + oz_, nz_);
    sys_.powertrain().linearize(t, zv_, sys_.modes(), nullptr, lin_);
    const Vec& J = sys_.powertrain().inertia();
    const double* lam = y + oz_ + nz_;
    for (int k = 0; k < nz_; ++k) {
      double r = (J[k] > 0 ? J[k] : 1.0) * yp[oz_ + k] - lin_.f[k];
      for (std::size_t a = 0; a < ptRows_.size(); ++a) r += lin_.R(ptRows_[a], k) * lam[a];
      F[oz_ + k] = r;
    }
    for (std::size_t a = 0; a < ptRows_.size(); ++a) F[oz_ + nz_ + static_cast<int>(a)] = lin_.g[ptRows_[a]];
    // Quadrature states: zdot - P(z, lambda_pt, zdot).
    lamFull_.setZero(static_cast<int>(lin_.active.size()));
    for (std::size_t a = 0; a < ptRows_.size(); ++a) lamFull_[ptRows_[a]] = lam[a];
    zpv_ = Eigen::Map<const Vec>(yp + oz_, nz_);
    const PowertrainContext solved = sys_.powertrain().context(t, zv_, sys_.modes(), &lamFull_, &zpv_, nullptr);
    for (const auto& e : sys_.model().powertrain())
      for (int k = 0; k < e->numStates(); ++k)
        if (e->isQuadrature(k)) F[oz_ + e->stateIndex(k)] = yp[oz_ + e->stateIndex(k)] - e->quadratureRate(solved, k);
  }

  // State from y (q, v, z) at t, with the current modes.
  void stateOf(double t, const double* y, State& s) const {
    s.t = t;
    s.q = Eigen::Map<const Vec>(y, nq_);
    s.v = Eigen::Map<const Vec>(y + nq_, nv_);
    s.z = Eigen::Map<const Vec>(y + oz_, nz_);
    s.modes = sys_.modes();
  }

  void roots(double t, const double* y, double* g) {
    stateOf(t, y, probe_);
    sys_.violations(t, probe_.q, probe_.v);  // kinematics of the probe into the workspace
    for (std::size_t e = 0; e < events_.size(); ++e) g[e] = events_[e]->value(probe_, sys_);
  }

  // ---- Sparse Jacobian -------------------------------------------------------------------
  // Builds the CSC pattern and the finite-difference column groups from the topology.
  void buildPattern() {
    const Model& m = sys_.model();
    const Workspace& ws = sys_.workspace();
    const int nb = m.numBodies();
    // Closed neighbourhoods: bodies that share a constraint or a coupling force.
    std::vector<std::set<int>> nbr(static_cast<std::size_t>(nb));
    for (int b = 0; b < nb; ++b) nbr[static_cast<std::size_t>(b)].insert(b);
    auto link = [&](int a, int b) {
      if (a < 0 || b < 0) return;
      nbr[static_cast<std::size_t>(a)].insert(b);
      nbr[static_cast<std::size_t>(b)].insert(a);
    };
    std::vector<std::vector<int>> rowsOfBody(static_cast<std::size_t>(nb));  // active rows touching b
    rowBodies_.assign(static_cast<std::size_t>(nc_), {});
    const auto& cs = m.constraints();
    for (std::size_t c = 0; c < cs.size(); ++c) {
      const int bi = cs[c]->bodyI().index() - 1, bj = cs[c]->bodyJ().index() - 1;
      link(bi, bj);
      for (int k = 0; k < cs[c]->numEquations(); ++k) {
        const int ra = ws.reducedRow[static_cast<std::size_t>(m.rowOffset(c) + k)];
        if (ra < 0) continue;
        for (int b : {bi, bj})
          if (b >= 0) {
            rowsOfBody[static_cast<std::size_t>(b)].push_back(ra);
            rowBodies_[static_cast<std::size_t>(ra)].push_back(b);
          }
      }
    }
    // Bodies the powertrain reads or loads: each touches every powertrain row, and the
    // powertrain's loads couple them with each other.
    std::vector<char> ptBody(static_cast<std::size_t>(nb), 0);
    if (nz_ > 0) {
      std::vector<int> read;
      for (const auto& e : m.powertrain())
        for (const Body* b : e->bodiesRead())
          if (b && !b->isGround()) read.push_back(b->index() - 1);
      for (int a : read) {
        ptBody[static_cast<std::size_t>(a)] = 1;
        for (int b : read) link(a, b);
      }
    }
    for (const auto& f : m.forces()) {
      if (f->couplesAllBodies()) {
        for (int a = 0; a < nb; ++a)
          for (int b = 0; b < nb; ++b) link(a, b);
        continue;
      }
      const auto bs = f->coupledBodies();
      for (const Body* a : bs)
        for (const Body* b : bs) link(a->index() - 1, b->index() - 1);
    }
    // Powertrain rows that may depend on the bodies: all but the quadratures (energy
    // bookkeeping), on which no other equation depends, so that leaving their dependence on
    // the bodies out of the iteration matrix only delays their own Newton correction.
    std::vector<int> ptDependentRows;
    if (nz_ > 0) {
      std::vector<char> quadrature(static_cast<std::size_t>(nz_), 0);
      for (const auto& e : m.powertrain())
        for (int k = 0; k < e->numStates(); ++k)
          if (e->isQuadrature(k)) quadrature[static_cast<std::size_t>(e->stateIndex(k))] = 1;
      for (int k = 0; k < nz_; ++k)
        if (!quadrature[static_cast<std::size_t>(k)]) ptDependentRows.push_back(oz_ + k);
      for (int r = oz_ + nz_; r < n_; ++r) ptDependentRows.push_back(r);
    }
    // Column entries.
    std::vector<std::vector<int>> colRows(static_cast<std::size_t>(n_));
    const int oc = nq_ + nv_, om = nq_ + nv_ + nc_;
    for (int b = 0; b < nb; ++b) {
      std::vector<int> rows;
      for (int nbb : nbr[static_cast<std::size_t>(b)]) {
        for (int k = 0; k < 7; ++k) rows.push_back(7 * nbb + k);
        for (int k = 0; k < 6; ++k) rows.push_back(nq_ + 6 * nbb + k);
      }
      for (int ra : rowsOfBody[static_cast<std::size_t>(b)]) {
        rows.push_back(oc + ra);
        if (ggl()) rows.push_back(om + ra);
      }
      if (ptBody[static_cast<std::size_t>(b)])
        for (int r : ptDependentRows) rows.push_back(r);
      std::sort(rows.begin(), rows.end());
      rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
      for (int k = 0; k < 7; ++k) colRows[static_cast<std::size_t>(7 * b + k)] = rows;
      for (int k = 0; k < 6; ++k) colRows[static_cast<std::size_t>(nq_ + 6 * b + k)] = rows;
      // The diagonal of the qdot block and the M block of vdot are inside these sets.
    }
    for (int ra = 0; ra < nc_; ++ra) {
      std::vector<int> rows;
      for (int b : rowBodies_[static_cast<std::size_t>(ra)])
        for (int k = 0; k < 6; ++k) rows.push_back(nq_ + 6 * b + k);
      std::sort(rows.begin(), rows.end());
      colRows[static_cast<std::size_t>(oc + ra)] = rows;
      if (ggl()) {
        std::vector<int> rq;
        for (int b : rowBodies_[static_cast<std::size_t>(ra)])
          for (int k = 0; k < 7; ++k) rq.push_back(7 * b + k);
        std::sort(rq.begin(), rq.end());
        colRows[static_cast<std::size_t>(om + ra)] = rq;
      }
    }
    // Powertrain columns (z and its multipliers) touch the powertrain rows and the velocity
    // rows of the bodies the powertrain loads; they are few and differenced one by one.
    std::vector<int> ptColumnRows;
    for (int b = 0; b < nb; ++b)
      if (ptBody[static_cast<std::size_t>(b)])
        for (int k = 0; k < 6; ++k) ptColumnRows.push_back(nq_ + 6 * b + k);
    for (int r = oz_; r < n_; ++r) ptColumnRows.push_back(r);
    std::sort(ptColumnRows.begin(), ptColumnRows.end());
    for (int c = oz_; c < n_; ++c) colRows[static_cast<std::size_t>(c)] = ptColumnRows;
    colPtr_.assign(static_cast<std::size_t>(n_) + 1, 0);
    rowIdx_.clear();
    for (int c = 0; c < n_; ++c) {
      for (int r : colRows[static_cast<std::size_t>(c)]) rowIdx_.push_back(r);
      colPtr_[static_cast<std::size_t>(c) + 1] = static_cast<sunindextype>(rowIdx_.size());
    }
    // Greedy colouring of bodies whose closed neighbourhoods are disjoint.
    color_.assign(static_cast<std::size_t>(nb), -1);
    ncolors_ = 0;
    for (int b = 0; b < nb; ++b) {
      std::set<int> banned;
      for (int a = 0; a < b; ++a) {
        bool overlap = false;
        for (int x : nbr[static_cast<std::size_t>(a)])
          if (nbr[static_cast<std::size_t>(b)].count(x)) { overlap = true; break; }
        if (overlap) banned.insert(color_[static_cast<std::size_t>(a)]);
      }
      int c = 0;
      while (banned.count(c)) ++c;
      color_[static_cast<std::size_t>(b)] = c;
      ncolors_ = std::max(ncolors_, c + 1);
    }
    Fp_.resize(n_);
    Fb_.resize(n_);
    yw_.resize(n_);
  }
  sunindextype nnz() const { return static_cast<sunindextype>(rowIdx_.size()); }

  // J = dF/dy + cj dF/dyp into the CSC matrix A.
  void jacobian(double t, double cj, const double* y, const double* yp, const double* F, SUNMatrix A) {
    sunindextype* cp = SUNSparseMatrix_IndexPointers(A);
    sunindextype* ri = SUNSparseMatrix_IndexValues(A);
    double* val = SUNSparseMatrix_Data(A);
    std::copy(colPtr_.begin(), colPtr_.end(), cp);
    std::copy(rowIdx_.begin(), rowIdx_.end(), ri);
    std::fill(val, val + nnz(), 0.0);
    const Model& m = sys_.model();
    const int nb = m.numBodies();
    auto entry = [&](int col, int row) -> double& {
      const auto* b = rowIdx_.data() + colPtr_[static_cast<std::size_t>(col)];
      const auto* e = rowIdx_.data() + colPtr_[static_cast<std::size_t>(col) + 1];
      const auto* it = std::lower_bound(b, e, static_cast<sunindextype>(row));
      if (it == e || *it != row) throw std::logic_error("IDA Jacobian entry outside its pattern");
      return val[it - rowIdx_.data()];
    };
    // q and v columns: forward differences, one body component per colour at a time.
    std::copy(y, y + n_, yw_.data());
    for (int c = 0; c < ncolors_; ++c) {
      for (int comp = 0; comp < 13; ++comp) {
        std::vector<std::pair<int, double>> cols;
        for (int b = 0; b < nb; ++b) {
          if (color_[static_cast<std::size_t>(b)] != c) continue;
          const int col = comp < 7 ? 7 * b + comp : nq_ + 6 * b + (comp - 7);
          const double h = 1e-8 * std::max(1.0, std::abs(y[col]));
          yw_[col] = y[col] + h;
          cols.push_back({col, h});
        }
        if (cols.empty()) continue;
        residual(t, yw_.data(), yp, Fp_.data());
        for (auto [col, h] : cols) {
          yw_[col] = y[col];
          const auto b0 = colPtr_[static_cast<std::size_t>(col)], b1 = colPtr_[static_cast<std::size_t>(col) + 1];
          for (auto p = b0; p < b1; ++p) val[p] = (Fp_[rowIdx_[static_cast<std::size_t>(p)]] - F[rowIdx_[static_cast<std::size_t>(p)]]) / h;
        }
      }
    }
    // Powertrain columns, one at a time.
    for (int col = oz_; col < n_; ++col) {
      const double h = 1e-8 * std::max(1.0, std::abs(y[col]));
      yw_[col] = y[col] + h;
      residual(t, yw_.data(), yp, Fp_.data());
      yw_[col] = y[col];
      const auto b0 = colPtr_[static_cast<std::size_t>(col)], b1 = colPtr_[static_cast<std::size_t>(col) + 1];
      for (auto p = b0; p < b1; ++p) val[p] = (Fp_[rowIdx_[static_cast<std::size_t>(p)]] - F[rowIdx_[static_cast<std::size_t>(p)]]) / h;
    }
    {
      const Vec& J = sys_.powertrain().inertia();
      for (int k = 0; k < nz_; ++k) entry(oz_ + k, oz_ + k) += cj * (J[k] > 0 ? J[k] : 1.0);
    }
    // Restore the workspace to the base point, then the blocks linear in yp, lambda, mu.
    residual(t, y, yp, Fb_.data());
    const Workspace& ws = sys_.workspace();
    for (int k = 0; k < nq_; ++k) entry(k, k) += cj;  // dFq/dqdot = I
    for (const auto& b : m.bodies()) {
      if (b->isGround()) continue;
      const int o = b->velocityOffset();
      for (int k = 0; k < 3; ++k) entry(nq_ + o + k, nq_ + o + k) += cj * b->mass();
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) entry(nq_ + o + 3 + j, nq_ + o + 3 + i) += cj * b->inertia()(i, j);
    }
    const auto& cs = m.constraints();
    const int oc = nq_ + nv_, om = nq_ + nv_ + nc_;
    for (std::size_t c = 0; c < cs.size(); ++c) {
      const Constraint& con = *cs[c];
      const Body* bodies[2] = {&con.bodyI(), &con.bodyJ()};
      for (int k = 0; k < con.numEquations(); ++k) {
        const int ra = ws.reducedRow[static_cast<std::size_t>(m.rowOffset(c) + k)];
        if (ra < 0) continue;
        for (int s = 0; s < 2; ++s) {
          if (bodies[s]->isGround()) continue;
          const Row6 J = s == 0 ? Row6(ws.eqs[c].jacI.row(k)) : Row6(ws.eqs[c].jacJ.row(k));
          const int o = bodies[s]->velocityOffset();
          for (int j = 0; j < 6; ++j) entry(oc + ra, nq_ + o + j) += J[j];  // dFv/dlambda
          if (ggl()) {
            const int oq = bodies[s]->coordinateOffset();
            const Eigen::Matrix<double, 1, 7> Grp = sys_.positionJacobianRow(Vec(Eigen::Map<const Vec>(y, nq_)), oq, J);
            for (int j = 0; j < 7; ++j) entry(om + ra, oq + j) -= Grp[j];  // dFq/dmu
          }
        }
      }
    }
  }

  int ncolors() const { return ncolors_; }
  std::exception_ptr error;  ///< an unexpected exception caught in a callback

 private:
  DynamicSystem& sys_;
  DaeFormulation form_;
  const std::vector<EventFunction*>& events_;
  int nq_ = 0, nv_ = 0, nc_ = 0, nz_ = 0, oz_ = 0, n_ = 0;
  std::vector<int> ptRows_;
  PowertrainAssembly::Linearization lin_;
  Vec zv_, zpv_, lamFull_;
  Vec qv_, vv_, qdot_, tmp_, tmpv_, Jv_;
  State probe_;
  std::vector<std::vector<int>> rowBodies_;
  std::vector<sunindextype> colPtr_, rowIdx_;
  std::vector<int> color_;
  int ncolors_ = 0;
  Vec Fp_, Fb_, yw_;
};

// No exception crosses a SUNDIALS callback: analysis failures ask IDA to retry with a
// smaller step (> 0); anything else aborts (< 0) and is kept to be reported after IDASolve.
int resFn(sunrealtype t, N_Vector yy, N_Vector yp, N_Vector rr, void* user) {
  Dae* dae = static_cast<Dae*>(user);
  try {
    dae->residual(t, N_VGetArrayPointer(yy), N_VGetArrayPointer(yp), N_VGetArrayPointer(rr));
    return 0;
  } catch (const NonFiniteError&) {
    dae->error = std::current_exception();  // bad data, not a step too large: stop
    return -1;
  } catch (const AnalysisError&) {
    return 1;
  } catch (...) {
    dae->error = std::current_exception();
    return -1;
  }
}

int rootFn(sunrealtype t, N_Vector yy, N_Vector, sunrealtype* g, void* user) {
  Dae* dae = static_cast<Dae*>(user);
  try {
    dae->roots(t, N_VGetArrayPointer(yy), g);
    return 0;
  } catch (...) {
    dae->error = std::current_exception();
    return -1;
  }
}

int jacFn(sunrealtype t, sunrealtype cj, N_Vector yy, N_Vector yp, N_Vector rr, SUNMatrix J, void* user,
          N_Vector, N_Vector, N_Vector) {
  try {
    static_cast<Dae*>(user)->jacobian(t, cj, N_VGetArrayPointer(yy), N_VGetArrayPointer(yp), N_VGetArrayPointer(rr), J);
    return 0;
  } catch (const AnalysisError&) {
    return 1;
  } catch (...) {
    static_cast<Dae*>(user)->error = std::current_exception();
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
  Dae dae(sys, form_, allEvents);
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
  auto consistent = [&]() {
    Vec vdot, lambda, qdot, zdot0, lamPt0;
    if (dae.nz() > 0) sys.projectPowertrain(state.t, state.q, state.v, state.z);
    sys.rates(state.t, state.q, state.v, state.z, vdot, lambda, zdot0, lamPt0);
    sys.qdotFromV(state.q, state.v, qdot);
    double* y = N_VGetArrayPointer(s.yy);
    double* yp = N_VGetArrayPointer(s.yp);
    std::fill(y, y + dae.size(), 0.0);
    std::fill(yp, yp + dae.size(), 0.0);
    Eigen::Map<Vec>(y, dae.nq()) = state.q;
    Eigen::Map<Vec>(y + dae.nq(), dae.nv()) = state.v;
    Eigen::Map<Vec>(y + dae.nq() + dae.nv(), dae.nc()) = lambda;
    Eigen::Map<Vec>(yp, dae.nq()) = qdot;
    Eigen::Map<Vec>(yp + dae.nq(), dae.nv()) = vdot;
    if (dae.nz() > 0) {
      Eigen::Map<Vec>(y + dae.zOffset(), dae.nz()) = state.z;
      Eigen::Map<Vec>(yp + dae.zOffset(), dae.nz()) = zdot0;
      for (std::size_t a = 0; a < dae.ptRows().size(); ++a) y[dae.zOffset() + dae.nz() + static_cast<int>(a)] = lamPt0[dae.ptRows()[a]];
    }
  };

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
    auto differential = [&](int k) {
      return k < dae.nq() + dae.nv() || (k >= dae.zOffset() && k < dae.zOffset() + dae.nz());
    };
    for (int k = 0; k < n; ++k) id[k] = differential(k) ? 1.0 : 0.0;
    s.mem = checkPtr(IDACreate(s.ctx), "IDACreate");
    check(IDAInit(s.mem, resFn, state.t, s.yy, s.yp), "IDAInit");
    check(IDASetUserData(s.mem, &dae), "IDASetUserData");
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
      s.A = checkPtr(SUNSparseMatrix(n, n, dae.nnz(), CSC_MAT, s.ctx), "SUNSparseMatrix");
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
  State lastWritten = state;  // where a pass through a singular configuration starts
  auto outputsDueAt = [&](double tret) {
    while (!schedule.done() && schedule.next() <= tret + 1e-13 * std::max(1.0, std::abs(tret))) {
      track(state);
      if (sink) sink->output(state, sys);
      lastWritten = state;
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
  // from the last point IDA reached to the next output times until the rows are well
  // conditioned again; IDA restarts there. "" or why the pass failed.
  double lastBridgeEnd = -INFINITY;
  int bridgesInARow = 0;
  auto bridge = [&](const std::string& why) -> std::string {
    // From the last state written, well before the singular pose: PECE tells the branches
    // apart by its history, which a start at the pose itself would lack.
    state = lastWritten;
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
        if (!sing.empty() && tret > lastBridgeEnd) {
          if (const std::string failed = bridge("IDA made no progress"); !failed.empty()) return finish(failed);
          continue;
        }
        return finish(atTime(tret) + stalled + (sing.empty() ? "" : "; " + sing));
      }
      if (steps >= opt_.maxSteps) return finish(atTime(tret) + "the step limit was reached");
      continue;
    }
    if (flag < 0 && !dae.error) {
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
      const bool atResume = lastBridgeEnd == lastWritten.t && stepsSinceStart == 0;
      if ((atResume || !sys.diagnoseSingularity(last.t, last.q).empty()) && bridgesInARow < kMaxBridgesInARow) {
        bridgesInARow = atResume ? bridgesInARow + 1 : 0;
        if (const std::string failed = bridge(flagName(flag)); !failed.empty()) return finish(failed);
        continue;
      }
    }
    if (flag < 0) {
      std::string why = flagName(flag);
      if (!idaMessage.empty()) why += " (" + idaMessage + ")";
      if (dae.error) {
        try {
          std::rethrow_exception(dae.error);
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
      // The handler may change modes, velocities or the active rows: re-initialise.
      if (const std::string failed = restart(); !failed.empty()) return finish(failed);
      continue;
    }
    track(state);
    if (sink) sink->output(state, sys);
    lastWritten = state;
    if (!violated.empty()) return finish(violated);
    schedule.advance();
  }
  return finish("");
}

}  // namespace odyn
