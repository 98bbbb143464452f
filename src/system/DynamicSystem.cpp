#include "odyn/system/DynamicSystem.h"

#include <algorithm>
#include <sstream>

#include "odyn/core/Error.h"
#include "odyn/system/ActiveRows.h"
#include "odyn/system/EventFunction.h"
#include "odyn/system/Evaluation.h"
#include "odyn/system/SingularAccelerations.h"

namespace odyn {

namespace {
// G(p) = [-e, -skew(e) + e0 I] (Haug 1989, eq. 6.3.15).
Eigen::Matrix<double, 3, 4> Gmat(const Quat& p) {
  Eigen::Matrix<double, 3, 4> G;
  G << -p[1], p[0], p[3], -p[2],
       -p[2], -p[3], p[0], p[1],
       -p[3], p[2], -p[1], p[0];
  return G;
}
}  // namespace

DynamicSystem::DynamicSystem(const Model& model, LinearAlgebra linearAlgebra)
    : model_(model), ws_(model), pt_(model), solver_(makeAugmentedSolver(linearAlgebra)) {
  kinView_ = std::make_unique<KinematicsView>(ws_.kin, ws_.modes);
  pt_.setBodies(nv() > 0 ? kinView_.get() : nullptr, nv());
}

void DynamicSystem::projectPowertrain(double t, const Vec& q, const Vec& v, Vec& z) {
  if (nv() > 0) updateKinematics(model_, q, v, ws_);
  pt_.project(t, z, ws_.modes, nullptr);
}

void DynamicSystem::addCouplingReactions(const Vec& lambdaPt, Vec& out) const {
  for (int r = 0; r < static_cast<int>(lin_.coupled.size()); ++r)
    if (lin_.active[static_cast<std::size_t>(r)] && lin_.coupled[static_cast<std::size_t>(r)])
      out += lin_.RQ.row(r).transpose() * lambdaPt[r];
}

void DynamicSystem::rates(double t, const Vec& q, const Vec& v, const Vec& z, Vec& vdot, Vec& lambda, Vec& zdot,
                          Vec& lambdaPt) {
  if (!coupled()) {
    if (nv() > 0) accelerations(t, q, v, vdot, lambda, &z);
    else { vdot.resize(0); lambda.resize(0); }
    if (nz() > 0) powertrainRates(t, z, zdot, lambdaPt);
    else { zdot.resize(0); lambdaPt.resize(0); }
    return;
  }
  // Base solutions: eq. 7 with the applied loads, eq. 8 with its internal rows.
  accelerations(t, q, v, vdot, lambda, &z);  // leaves the kinematics of (q, v) in ws_ and K_mb factored
  pt_.linearize(t, z, ws_.modes, nullptr, lin_);
  const Vec& J = pt_.inertia();
  const auto& sp = pt_.speedStates();
  const int ns = static_cast<int>(sp.size()), nr = pt_.nRows(), nv = this->nv(), na = ws_.numActive;
  CoupledScratch& x = cs_;
  x.internal.clear();
  x.coupling.clear();
  for (int r = 0; r < nr; ++r)
    if (lin_.active[static_cast<std::size_t>(r)]) (lin_.coupled[static_cast<std::size_t>(r)] ? x.coupling : x.internal).push_back(r);
  const int ni = static_cast<int>(x.internal.size()), nc = static_cast<int>(x.coupling.size());
  pt_.speedSystem(lin_, x.internal, x.K, x.b);
  x.luK.compute(x.K);
  x.y0 = x.luK.solve(x.b);
  // Influence of each coupling multiplier on both systems.
  x.Xq.resize(nv + na, nc);
  x.Xz.resize(ns + ni, nc);
  x.rq.resize(nv + na);
  x.rz.resize(ns + ni);
  for (int c = 0; c < nc; ++c) {
    const int r = x.coupling[static_cast<std::size_t>(c)];
    x.rq.setZero();
    x.rq.head(nv) = lin_.RQ.row(r).transpose();
    solver_->solve(x.rq);
    x.Xq.col(c) = x.rq;
    x.rz.setZero();
    for (int i = 0; i < ns; ++i) x.rz[i] = lin_.R(r, sp[static_cast<std::size_t>(i)]);
    x.tz = x.luK.solve(x.rz);
    x.Xz.col(c) = x.tz;
  }
  x.A.resize(nc, nc);
  x.rhs.resize(nc);
  for (int a = 0; a < nc; ++a) {
    const int r = x.coupling[static_cast<std::size_t>(a)];
    double base = lin_.PsiQ.row(r).dot(vdot) - lin_.gamma[r];
    for (int i = 0; i < ns; ++i) base += lin_.Psi(r, sp[static_cast<std::size_t>(i)]) * x.y0[i];
    x.rhs[a] = base;
    for (int c = 0; c < nc; ++c) {
      double v1 = lin_.PsiQ.row(r).dot(x.Xq.col(c).head(nv));
      for (int i = 0; i < ns; ++i) v1 += lin_.Psi(r, sp[static_cast<std::size_t>(i)]) * x.Xz(i, c);
      x.A(a, c) = v1;
    }
  }
  x.luA.compute(x.A);
  x.lc = x.luA.solve(x.rhs);
  vdot.noalias() -= x.Xq.topRows(nv) * x.lc;
  lambda.noalias() -= x.Xq.bottomRows(na) * x.lc;
  x.y = x.y0;
  x.y.noalias() -= x.Xz * x.lc;
  zdot.resize(nz());
  lambdaPt.setZero(nr);
  for (int k = 0; k < nz(); ++k)
    if (!(J[k] > 0)) zdot[k] = lin_.f[k];
  for (int i = 0; i < ns; ++i) zdot[sp[static_cast<std::size_t>(i)]] = x.y[i];
  for (int a = 0; a < ni; ++a) lambdaPt[x.internal[static_cast<std::size_t>(a)]] = x.y[ns + a];
  for (int c = 0; c < nc; ++c) lambdaPt[x.coupling[static_cast<std::size_t>(c)]] = x.lc[c];
  const PowertrainContext solved = pt_.context(t, z, ws_.modes, &lambdaPt, &zdot, nullptr);
  for (const auto& e : model_.powertrain())
    for (int k = 0; k < e->numStates(); ++k)
      if (e->isQuadrature(k)) zdot[e->stateIndex(k)] = e->quadratureRate(solved, k);
}

DynamicSystem::~DynamicSystem() = default;

void DynamicSystem::powertrainRates(double t, const Vec& z, Vec& zdot, Vec& lambda) {
  pt_.solve(t, z, ws_.modes, nullptr, zdot, lambda);
}

void DynamicSystem::projectPowertrain(double t, Vec& z) { pt_.project(t, z, ws_.modes, nullptr); }

class DynamicSystem::ElementEvent final : public EventFunction {
 public:
  ElementEvent(DynamicSystem& sys, const PowertrainElement& e, int k) : sys_(sys), e_(e), k_(k) {}
  std::string name() const override { return e_.name() + "#" + std::to_string(k_); }
  double value(const State& s, const DynamicSystem&) const override {
    const SolvedState& x = sys_.solvedForEvents(s);
    const PowertrainContext ctx = sys_.pt_.context(s.t, s.z, s.modes, &x.lambdaPt, &x.zdot, nullptr);
    return e_.switchingFunction(ctx, k_);
  }
  bool handle(State& s) override {
    Vec vdot, lmb, zdot, lambda;
    sys_.rates(s.t, s.q, s.v, s.z, vdot, lmb, zdot, lambda);
    const PowertrainContext ctx = sys_.pt_.context(s.t, s.z, s.modes, &lambda, &zdot, nullptr);
    std::vector<int> modes = s.modes;
    e_.handleEvent(ctx, k_, modes);
    // Let every element check the new modes against the system solved with them.
    sys_.setModes(modes);
    sys_.projectPowertrain(s.t, s.q, s.v, s.z);
    sys_.rates(s.t, s.q, s.v, s.z, vdot, lmb, zdot, lambda);
    const PowertrainContext after = sys_.pt_.context(s.t, s.z, modes, &lambda, &zdot, nullptr);
    std::vector<int> checked = modes;
    for (const auto& e : sys_.model().powertrain()) e->validateModes(after, checked);
    if (checked != modes) {
      sys_.setModes(checked);
      sys_.projectPowertrain(s.t, s.q, s.v, s.z);
    }
    const bool changed = checked != s.modes;
    s.modes = checked;
    return changed;
  }

 private:
  DynamicSystem& sys_;
  const PowertrainElement& e_;
  int k_;
};

// The solution of eq. 9 depends on (t, q, v, z, modes) only (time functions are pure, and
// the powertrain multipliers do not depend on which redundant rows are active), so that is
// the key. A hit does not re-evaluate the workspace's kinematics: the integrators evaluate
// the state's kinematics (violations()) before asking for switching functions.
const DynamicSystem::SolvedState& DynamicSystem::solvedForEvents(const State& s) {
  SolvedState& c = eventCache_;
  const bool same = c.valid && c.state.t == s.t && c.state.modes == s.modes && c.state.q.size() == s.q.size() &&
                    c.state.q == s.q && c.state.v == s.v && c.state.z == s.z;
  if (same) return c;
  c.valid = false;  // stays invalid if the solve throws
  // The workspace's modes are restored however the solve ends (scratch kept: no allocation).
  c.savedModes = ws_.modes;
  struct RestoreModes {
    std::vector<int>& target;
    const std::vector<int>& saved;
    ~RestoreModes() { target = saved; }
  } restore{ws_.modes, c.savedModes};
  ws_.modes = s.modes;
  rates(s.t, s.q, s.v, s.z, c.vdot, c.lambda, c.zdot, c.lambdaPt);
  c.state = s;
  c.valid = true;
  return c;
}

namespace {

// A force element's switching function: read from the state's kinematics, handled by the
// restart alone.
class ForceEvent final : public EventFunction {
 public:
  ForceEvent(const Model& model, Workspace& ws, const Force& f, int k) : model_(model), ws_(ws), f_(f), k_(k) {}
  std::string name() const override { return f_.name() + "#" + std::to_string(k_); }
  double value(const State& s, const DynamicSystem&) const override {
    updateKinematics(model_, s.q, s.v, ws_);
    return f_.switchingFunction(KinematicsView(ws_.kin, s.modes), s.t, k_);
  }
  bool handle(State&) override { return false; }

 private:
  const Model& model_;
  Workspace& ws_;
  const Force& f_;
  const int k_;
};

// A constraint's switching function (a coupler's revolution window): the handler updates
// the element's modes from the state's kinematics.
class ConstraintEvent final : public EventFunction {
 public:
  ConstraintEvent(const Model& model, Workspace& ws, const Constraint& c, int k) : model_(model), ws_(ws), c_(c), k_(k) {}
  std::string name() const override { return c_.name() + "#" + std::to_string(k_); }
  double value(const State& s, const DynamicSystem&) const override {
    updateKinematics(model_, s.q, s.v, ws_);
    return c_.switchingFunction(ConstraintContext{ws_.kin, s.modes}, k_);
  }
  bool handle(State& s) override {
    updateKinematics(model_, s.q, s.v, ws_);
    std::vector<int> modes = s.modes;
    c_.handleEvent(ConstraintContext{ws_.kin, s.modes}, k_, modes);
    const bool changed = modes != s.modes;
    s.modes = modes;
    ws_.modes = modes;
    return changed;
  }

 private:
  const Model& model_;
  Workspace& ws_;
  const Constraint& c_;
  const int k_;
};

}  // namespace

std::vector<EventFunction*> DynamicSystem::elementEvents() {
  if (elementEvents_.empty()) {
    for (const auto& e : model_.powertrain())
      for (int k = 0; k < e->numSwitchingFunctions(); ++k)
        elementEvents_.push_back(std::make_unique<ElementEvent>(*this, *e, k));
    for (const auto& f : model_.forces())
      for (int k = 0; k < f->numSwitchingFunctions(); ++k)
        elementEvents_.push_back(std::make_unique<ForceEvent>(model_, ws_, *f, k));
    for (const auto& c : model_.constraints())
      for (int k = 0; k < c->numSwitchingFunctions(); ++k)
        elementEvents_.push_back(std::make_unique<ConstraintEvent>(model_, ws_, *c, k));
  }
  std::vector<EventFunction*> out;
  for (auto& e : elementEvents_) out.push_back(e.get());
  return out;
}

DofReport DynamicSystem::selectIndependentRows(double t, const Vec& q) {
  updateKinematics(model_, q, zeroVelocities(), ws_);
  evaluateConstraints(model_, t, ws_);
  DofReport r = analyzeDof(model_, ws_);
  // A loop's redundancy is exact only on the constraints: the state's drift off them (1e-8
  // after a long run) makes a redundant row independent at that size, above the analysis'
  // 1e-9, and a choice that keeps it is nearly singular. The redundancy found at the first
  // choice (a consistent start) persists while the loop moves, so a choice that finds fewer
  // dependent rows looks again at 1e-6, and takes that if it does not exceed the first count.
  const auto found = static_cast<int>(r.redundant.size());
  if (firstRedundancy_ < 0) {
    firstRedundancy_ = found;
  } else if (found < firstRedundancy_) {
    DofReport loose = analyzeDof(model_, ws_, 1e-6);
    if (static_cast<int>(loose.redundant.size()) <= firstRedundancy_) r = std::move(loose);
    else r = analyzeDof(model_, ws_);
  }
  eventCache_.valid = false;
  if (nv() > 0) solver_->analyzePattern(model_, ws_);
  rhs_.resize(nv() + nc());
  Jv_.resize(nc());
  return r;
}

bool DynamicSystem::reselectRows(double t, const Vec& q, std::string* dropped) {
  if (nv() == 0) return false;
  const std::vector<char> before = ws_.activeRow;
  // Eq. 7's conditioning at (t, q) with the rows now kept, then with a fresh choice. The
  // fresh choice is taken only when it is clearly better: at a singular configuration (a
  // crank through its dead centre) every choice is ill-conditioned for an instant, and a
  // choice made there can drop a row that is dependent only at that instant.
  auto conditioning = [&]() {
    updateKinematics(model_, q, zeroVelocities(), ws_);
    evaluateConstraints(model_, t, ws_);
    try {
      solver_->factorize(model_, ws_);
      return solver_->rcond();
    } catch (const AnalysisError&) {
      return 0.0;
    }
  };
  const double rcBefore = conditioning();
  const DofReport r = selectIndependentRows(t, q);
  if (ws_.activeRow == before) return false;
  const double rcAfter = conditioning();
  if (!(rcAfter > 10 * rcBefore)) {
    useRows(before);
    return false;
  }
  if (dropped) {
    dropped->clear();
    for (const auto& e : r.redundant) *dropped += (dropped->empty() ? "" : ", ") + e.equation + " of " + e.element;
  }
  return true;
}

bool DynamicSystem::switchToBetterRows(double t, const Vec& q, std::string* dropped) {
  if (nv() == 0 || firstRedundancy_ <= 0) return false;
  const std::vector<char> before = ws_.activeRow;
  updateKinematics(model_, q, zeroVelocities(), ws_);
  evaluateConstraints(model_, t, ws_);
  eventCache_.valid = false;  // the workspace now holds (t, q) at rest
  const DofReport r = analyzeDof(model_, ws_);  // sets the active rows: the solver is re-prepared below if they changed
  // Not near a singular pose, where a fresh choice finds more dependent rows than the start's.
  if (ws_.activeRow == before || static_cast<int>(r.redundant.size()) != firstRedundancy_) {
    ws_.setActiveRows(before);
    return false;
  }
  const std::vector<char> fresh = ws_.activeRow;
  const double freshIndependence = weakestActiveEquation(model_, ws_).independence;
  ws_.setActiveRows(before);  // the solver keeps its preparation for these
  // Hysteresis: near the pose where two choices are equally good (45 deg of yaw for a
  // revolute's x and y rows) the choice would flip back and forth.
  if (!(freshIndependence > 2 * weakestActiveEquation(model_, ws_).independence)) return false;
  useRows(fresh);
  if (dropped) {
    dropped->clear();
    for (const auto& e : r.redundant) *dropped += (dropped->empty() ? "" : ", ") + e.equation + " of " + e.element;
  }
  return true;
}

void DynamicSystem::useRows(const std::vector<char>& mask) {
  ws_.setActiveRows(mask);
  if (nv() > 0) solver_->analyzePattern(model_, ws_);
  rhs_.resize(nv() + nc());
  Jv_.resize(nc());
  eventCache_.valid = false;
}

double DynamicSystem::freshChoiceIndependence(double t, const Vec& q) {
  const std::vector<char> before = ws_.activeRow;
  selectIndependentRows(t, q);
  const double independence = weakestActiveEquation(model_, ws_).independence;
  useRows(before);
  return independence;
}

double DynamicSystem::eq7Rcond() const { return solver_->rcond(); }

void DynamicSystem::evaluateAppliedLoads(double t, const Vec* z) {
  evaluateForces(model_, t, ws_);
  if (z) pt_.addBodyLoads(t, *z, ws_.modes, ws_.Q);
}

void DynamicSystem::accelerations(double t, const Vec& q, const Vec& v, Vec& vdot, Vec& lambda, const Vec* z) {
  if (nv() == 0) {  // a powertrain-only model
    vdot.resize(0);
    lambda.resize(0);
    return;
  }
  updateKinematics(model_, q, v, ws_);
  evaluateConstraints(model_, t, ws_);
  evaluateAppliedLoads(t, z);
  // A singular configuration: the rows lose rank for an instant, and near it the direct
  // solve divides by a vanishing pivot (accelerations of 1e5 and more that are rounding).
  // Without powertrain rows tied to the bodies (whose elimination needs the
  // factorization), eq. 7 is then solved with the minimum-norm multipliers, which stay
  // bounded there (SingularAccelerations.h).
  bool singular = false;
  try {
    solver_->factorize(model_, ws_);
    singular = solver_->rcond() < kSingularRcond;
  } catch (const AnalysisError&) {
    if (coupled()) throw;
    singular = true;
  }
  if (singular && !coupled()) {
    minimumNormAccelerations(model_, ws_, ws_.Q, vdot, lambda);
    ++singularSolves_;
    return;
  }
  rhs_.resize(solver_->size());
  rhs_.head(nv()) = ws_.Q;
  for (int r = 0; r < ws_.gamma.size(); ++r) {
    const int ra = ws_.reducedRow[static_cast<std::size_t>(r)];
    if (ra >= 0) rhs_[nv() + ra] = ws_.gamma[r];
  }
  solver_->solve(rhs_);
  vdot = rhs_.head(nv());
  lambda = rhs_.tail(nc());
}

void DynamicSystem::positionConstraints(double t, const Vec& q, Vec& g, Mat* G) {
  updateKinematics(model_, q, zeroVelocities(), ws_);
  evaluateConstraints(model_, t, ws_);
  g.resize(nPositionRows());
  for (int r = 0; r < ws_.phi.size(); ++r) {
    const int ra = ws_.reducedRow[static_cast<std::size_t>(r)];
    if (ra >= 0) g[ra] = ws_.phi[r];
  }
  for (const auto& b : model_.bodies()) {
    if (!b->rotates()) continue;
    const Quat p = q.segment<4>(b->coordinateOffset() + 3);
    g[nc() + b->normalizationIndex()] = 0.5 * (p.squaredNorm() - 1.0);
  }
  if (!G) return;
  G->setZero(nPositionRows(), nq());
  forEachActiveBlock(model_, ws_, [&](int ra, const Body& b, const Row6& J) {
    const int o = b.coordinateOffset();
    G->block<1, 3>(ra, o) += J.head<3>();
    if (!b.rotates()) return;
    const Quat p = q.segment<4>(o + 3).normalized();
    // delta pi' = 2 G(p) delta p for unit p (Phi is invariant to the scale of p).
    G->block<1, 4>(ra, o + 3) += 2.0 * J.tail<3>() * Gmat(p);
  });
  for (const auto& b : model_.bodies()) {
    if (!b->rotates()) continue;
    const int o = b->coordinateOffset();
    G->block<1, 4>(nc() + b->normalizationIndex(), o + 3) = q.segment<4>(o + 3).transpose();
  }
}

// The pattern of Gt from the blocks forEachActiveBlock visits (a block's 7 entries in the
// column of its row) and the normalisation rows; duplicates are summed, and each visit's
// slots point at its entries' values.
void DynamicSystem::buildPositionPattern(SparseMat& Gt) {
  std::vector<Eigen::Triplet<double, int>> entries;
  forEachActiveBlock(model_, ws_, [&](int ra, const Body& b, const Row6&) {
    for (int k = 0; k < b.numCoordinates(); ++k) entries.emplace_back(b.coordinateOffset() + k, ra, 1.0);
  });
  for (const auto& b : model_.bodies())
    if (b->rotates())
      for (int k = 3; k < kCoordsPerBody; ++k) entries.emplace_back(b->coordinateOffset() + k, nc() + b->normalizationIndex(), 1.0);
  Gt.resize(nq(), nPositionRows());
  Gt.setFromTriplets(entries.begin(), entries.end());
  Gt.makeCompressed();
  gtPattern_.slots.clear();
  for (const auto& e : entries) {
    const int* begin = Gt.innerIndexPtr() + Gt.outerIndexPtr()[e.col()];
    const int* end = Gt.innerIndexPtr() + Gt.outerIndexPtr()[e.col() + 1];
    gtPattern_.slots.push_back(static_cast<int>(std::lower_bound(begin, end, e.row()) - Gt.innerIndexPtr()));
  }
  gtPattern_.activeRows = ws_.activeRow;
  gtPattern_.outer.assign(Gt.outerIndexPtr(), Gt.outerIndexPtr() + Gt.outerSize() + 1);
  gtPattern_.inner.assign(Gt.innerIndexPtr(), Gt.innerIndexPtr() + Gt.nonZeros());
  gtPattern_.built = true;
}

// Whether Gt holds the pattern built last for the current active rows (a caller may keep
// several matrices).
bool DynamicSystem::holdsPositionPattern(const SparseMat& Gt) const {
  return gtPattern_.built && gtPattern_.activeRows == ws_.activeRow && Gt.rows() == nq() &&
         Gt.cols() == nPositionRows() && Gt.isCompressed() &&
         std::equal(gtPattern_.outer.begin(), gtPattern_.outer.end(), Gt.outerIndexPtr()) &&
         Gt.nonZeros() == static_cast<Eigen::Index>(gtPattern_.inner.size()) &&
         std::equal(gtPattern_.inner.begin(), gtPattern_.inner.end(), Gt.innerIndexPtr());
}

void DynamicSystem::positionConstraints(double t, const Vec& q, Vec& g, SparseMat& Gt) {
  positionConstraints(t, q, g, static_cast<Mat*>(nullptr));
  if (!holdsPositionPattern(Gt)) buildPositionPattern(Gt);
  double* values = Gt.valuePtr();
  std::fill(values, values + Gt.nonZeros(), 0.0);
  std::size_t s = 0;
  forEachActiveBlock(model_, ws_, [&](int, const Body& b, const Row6& J) {
    const Eigen::Matrix<double, 1, 7> row = positionJacobianRow(q, b, J);
    for (int k = 0; k < b.numCoordinates(); ++k) values[gtPattern_.slots[s++]] += row[k];
  });
  for (const auto& b : model_.bodies())
    if (b->rotates())
      for (int k = 3; k < kCoordsPerBody; ++k) values[gtPattern_.slots[s++]] = q[b->coordinateOffset() + k];
}

Eigen::Matrix<double, 1, 7> DynamicSystem::positionJacobianRow(const Eigen::Ref<const Vec>& q, const Body& b,
                                                               const Row6& J) const {
  Eigen::Matrix<double, 1, 7> row;
  row.head<3>() = J.head<3>();
  if (b.rotates()) row.tail<4>() = 2.0 * J.tail<3>() * Gmat(q.segment<4>(b.coordinateOffset() + 3).normalized());
  else row.tail<4>().setZero();
  return row;
}

void DynamicSystem::addPositionJacobianTransposeTimes(const Vec& q, const Eigen::Ref<const Vec>& mu, Vec& out) const {
  forEachActiveBlock(model_, ws_, [&](int ra, const Body& b, const Row6& J) {
    const int o = b.coordinateOffset();
    if (b.rotates()) out.segment<7>(o) += positionJacobianRow(q, b, J).transpose() * mu[ra];
    else out.segment<3>(o) += J.head<3>().transpose() * mu[ra];
  });
}

void DynamicSystem::velocityRhs(double t, const Vec& q, Vec& rhs) {
  updateKinematics(model_, q, zeroVelocities(), ws_);
  evaluateConstraints(model_, t, ws_);
  rhs.setZero(nPositionRows());
  for (int r = 0; r < ws_.nu.size(); ++r) {
    const int ra = ws_.reducedRow[static_cast<std::size_t>(r)];
    if (ra >= 0) rhs[ra] = ws_.nu[r];
  }
}

void DynamicSystem::qdotFromV(const Vec& q, const Vec& v, Vec& qdot) const {
  qdot.resize(nq());
  for (const auto& b : model_.bodies()) {
    if (b->isGround()) continue;
    const int oq = b->coordinateOffset(), ov = b->velocityOffset();
    qdot.segment<3>(oq) = v.segment<3>(ov);
    if (!b->rotates()) continue;
    const Quat p = q.segment<4>(oq + 3);
    qdot.segment<4>(oq + 3) = 0.5 * Gmat(p).transpose() * v.segment<3>(ov + 3);
  }
}

void DynamicSystem::vFromQdot(const Vec& q, const Vec& qdot, Vec& v) const {
  v.resize(nv());
  for (const auto& b : model_.bodies()) {
    if (b->isGround()) continue;
    const int oq = b->coordinateOffset(), ov = b->velocityOffset();
    v.segment<3>(ov) = qdot.segment<3>(oq);
    if (!b->rotates()) continue;
    const Quat p = q.segment<4>(oq + 3);
    v.segment<3>(ov + 3) = 2.0 * Gmat(p) * qdot.segment<4>(oq + 3);
  }
}

void DynamicSystem::qddotFromVdot(const Vec& q, const Vec& v, const Vec& vdot, Vec& qddot) const {
  qddot.resize(nq());
  for (const auto& b : model_.bodies()) {
    if (b->isGround()) continue;
    const int oq = b->coordinateOffset(), ov = b->velocityOffset();
    qddot.segment<3>(oq) = vdot.segment<3>(ov);
    if (!b->rotates()) continue;
    const Quat p = q.segment<4>(oq + 3);
    const Vec3 w = v.segment<3>(ov + 3);
    qddot.segment<4>(oq + 3) = 0.5 * Gmat(p).transpose() * vdot.segment<3>(ov + 3) - 0.25 * w.squaredNorm() * p;
  }
}

std::string DynamicSystem::diagnoseSingularity(double t, const Vec& q) {
  updateKinematics(model_, q, zeroVelocities(), ws_);
  evaluateConstraints(model_, t, ws_);
  const WeakestEquation w = weakestActiveEquation(model_, ws_);
  if (w.independence > 1e-2) return "";
  std::ostringstream os;
  os.precision(3);
  os << "the mechanism is at or near a singular configuration: equation '" << w.equation.equation
     << "' of " << w.equation.kind << " '" << w.equation.element
     << "' has become dependent on the others (independence " << w.independence << ")";
  return os.str();
}

std::pair<double, double> DynamicSystem::violations(double t, const Vec& q, const Vec& v) {
  updateKinematics(model_, q, v, ws_);
  evaluateConstraints(model_, t, ws_);
  double pos = ws_.phi.size() ? ws_.phi.cwiseAbs().maxCoeff() : 0.0;
  double vel = 0;
  const auto& cs = model_.constraints();
  for (std::size_t c = 0; c < cs.size(); ++c) {
    const Constraint& con = *cs[c];
    for (int k = 0; k < con.numEquations(); ++k) {
      double s = -ws_.eqs[c].nu[k];
      for (int b = 0; b < con.numBodies(); ++b) {
        const Body& body = con.body(b);
        for (int j = 0; j < body.numVelocities(); ++j) s += ws_.eqs[c].jac[b](k, j) * v[body.velocityOffset() + j];
      }
      vel = std::max(vel, std::abs(s));
    }
  }
  return {pos, vel};
}

std::string DynamicSystem::describeViolations(double limit) const {
  std::ostringstream os;
  os.precision(3);
  int listed = 0;
  const auto& cs = model_.constraints();
  for (std::size_t c = 0; c < cs.size() && listed < 5; ++c)
    for (int k = 0; k < cs[c]->numEquations() && listed < 5; ++k) {
      const int row = model_.rowOffset(c) + k;
      const double v = std::abs(ws_.phi[row]);
      if (!(v <= limit)) {
        os << (listed++ ? "; " : "") << "equation '" << cs[c]->equationName(k) << "' of " << cs[c]->kind() << " '"
           << cs[c]->name() << "' by " << v
           << (ws_.reducedRow[static_cast<std::size_t>(row)] < 0 ? " (dropped as redundant at the start: it is not)" : "");
      }
    }
  return os.str();
}

}  // namespace odyn
