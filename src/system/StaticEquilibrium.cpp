#include "odyn/system/StaticEquilibrium.h"

#include <Eigen/QR>
#include <Eigen/SparseCholesky>
#include <cmath>
#include <sstream>

#include "odyn/core/Error.h"
#include "odyn/system/Evaluation.h"
#include "odyn/system/KinematicAnalysis.h"

namespace odyn {

namespace {

// R = [Q(q) - Phi_q^T lambda; Phi(q)] over the active rows, at v = 0.
Vec residual(const Model& model, const Vec& q, double t, const Vec& lam, Workspace& ws) {
  const int nv = model.numVelocities();
  updateKinematics(model, q, Vec::Zero(nv), ws);
  evaluateConstraints(model, t, ws);
  evaluateForces(model, t, ws);
  const auto J = sparseConstraintJacobian(model, ws, true);
  Vec R(nv + ws.numActive);
  R.head(nv) = ws.Q - J.transpose() * lam;
  for (int r = 0; r < ws.phi.size(); ++r)
    if (ws.reducedRow[static_cast<std::size_t>(r)] >= 0) R[nv + ws.reducedRow[static_cast<std::size_t>(r)]] = ws.phi[r];
  return R;
}

// The Newton step [dq; dlambda] of the static residual R at (q, lambda): K from central
// differences in velocity space, the multiplier columns exact. R is re-evaluated at q.
Vec newtonStep(const Model& model, const State& state, const Vec& lam, Workspace& ws, const StaticOptions& options,
               Mat& K, Vec& R) {
  const int nv = model.numVelocities(), na = ws.numActive;
  for (int k = 0; k < nv; ++k) {
    const double h = 1e-6;
    Vec dx = Vec::Zero(nv);
    dx[k] = h;
    Vec qp = state.q, qm = state.q;
    incrementCoordinates(model, qp, dx);
    incrementCoordinates(model, qm, -dx);
    K.col(k) = (residual(model, qp, state.t, lam, ws) - residual(model, qm, state.t, lam, ws)) / (2 * h);
  }
  R = residual(model, state.q, state.t, lam, ws);
  const Mat J = denseConstraintJacobian(model, ws, true);
  K.topRightCorner(nv, na) = -J.transpose();
  K.bottomRightCorner(na, na).setZero();
  Eigen::ColPivHouseholderQR<Mat> qr(K);
  if (qr.rank() < K.rows() && options.allowNeutralDirections) return Eigen::CompleteOrthogonalDecomposition<Mat>(K).solve(-R);
  if (qr.rank() < K.rows()) {
    std::ostringstream os;
    os << "static equilibrium: the stiffness is singular (rank " << qr.rank() << " of " << K.rows()
       << "); the model has a direction with no restoring force";
    throw AnalysisError(os.str());
  }
  return qr.solve(-R);
}

}  // namespace

StaticResult solveStaticEquilibrium(const Model& model, State& state, Workspace& ws,
                                    const StaticOptions& options) {
  if (model.numVelocities() == 0) return StaticResult{};  // no bodies: nothing to balance
  assemblePositions(model, state, ws);
  state.v.setZero();
  const int nv = model.numVelocities();
  const int na = ws.numActive;
  // Initial multipliers: least-squares balance of the applied loads.
  Vec lam = Vec::Zero(na);
  {
    updateKinematics(model, state.q, state.v, ws);
    evaluateConstraints(model, state.t, ws);
    evaluateForces(model, state.t, ws);
    const auto J = sparseConstraintJacobian(model, ws, true);
    if (na > 0) {
      Eigen::SparseMatrix<double> JJt = J * J.transpose();
      Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(JJt);
      lam = ldlt.solve(J * ws.Q);
    }
  }
  const double loadScale = std::max(ws.Q.cwiseAbs().maxCoeff(), 1e-12);
  auto norm = [&](const Vec& R) {
    return std::max(R.head(nv).cwiseAbs().maxCoeff() / loadScale,
                    na ? R.tail(na).cwiseAbs().maxCoeff() : 0.0);
  };
  StaticResult res;
  Vec R = residual(model, state.q, state.t, lam, ws);
  double rn = norm(R);
  Mat K(nv + na, nv + na);
  for (int it = 0;; ++it) {
    res.iterations = it;
    if (rn < options.tolerance) break;
    if (it == options.maxIterations) {
      std::ostringstream os;
      os << "static equilibrium did not converge in " << options.maxIterations
         << " iterations (relative force residual " << rn << ")";
      throw AnalysisError(os.str());
    }
    const Vec step = newtonStep(model, state, lam, ws, options, K, R);
    double alpha = 1.0;
    const Vec q0 = state.q, lam0 = lam;
    for (int ls = 0; ls < 20; ++ls) {
      state.q = q0;
      incrementCoordinates(model, state.q, alpha * step.head(nv));
      lam = lam0 + alpha * step.tail(na);
      const Vec Rt = residual(model, state.q, state.t, lam, ws);
      const double rt = norm(Rt);
      if (rt < rn || ls == 19) { R = Rt; rn = rt; break; }
      alpha *= 0.5;
    }
  }
  res.residual = rn;
  res.lambda = Vec::Zero(model.numEquations());
  for (int r = 0; r < model.numEquations(); ++r)
    if (ws.reducedRow[static_cast<std::size_t>(r)] >= 0) res.lambda[r] = lam[ws.reducedRow[static_cast<std::size_t>(r)]];
  updateKinematics(model, state.q, state.v, ws);
  return res;
}

}  // namespace odyn
