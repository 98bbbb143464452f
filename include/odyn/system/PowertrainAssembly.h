#pragma once
// Assembles and solves the powertrain's eq. 8 (weighted by the shaft inertias) over the
// active constraint rows. It knows elements only through PowertrainElement.
#include <vector>

#include <Eigen/LU>

#include "odyn/core/Types.h"
#include "odyn/system/Model.h"

namespace odyn {

class PowertrainAssembly {
 public:
  explicit PowertrainAssembly(const Model& model);

  int nz() const { return nz_; }
  int nRows() const { return nRows_; }
  /// Inertia of each state (0 for first-order states).
  const Vec& inertia() const { return inertia_; }

  /// zdot and the multipliers (by global row, 0 on inactive rows) at (t, z, modes).
  /// Throws AnalysisError naming the element when the system is singular.
  void solve(double t, const Vec& z, const std::vector<int>& modes, const Vec* external, Vec& zdot,
             Vec& lambda);
  /// Moves the speed states the least (inertia-weighted) so that every active row holds.
  void project(double t, Vec& z, const std::vector<int>& modes, const Vec* external);
  /// For IDA: f (torques and rates), the active rows' values g, and Psi, R, over all rows
  /// (inactive rows have zero coefficients and are flagged).
  struct Linearization {
    Vec f, gamma, g;
    Mat Psi, R;        ///< over the powertrain states
    Mat PsiQ, RQ;      ///< over the body velocities (coupling rows only)
    std::vector<char> active, coupled;
  };
  /// The body kinematics coupling rows read (set by DynamicSystem; nv velocities).
  void setBodies(const KinematicsView* bodies, int nv) { bodies_ = bodies; nv_ = nv; }
  /// Whether any row may couple with the bodies (then solve() is not enough: DynamicSystem
  /// solves eq. 9 as a whole).
  bool hasCouplingRows() const { return hasCoupling_; }
  /// Whether any element applies loads to the bodies (force coupling).
  bool loadsBodies() const { return loadsBodies_; }
  /// Adds the elements' body loads at (t, z, modes) to Q (nv entries), with the body
  /// kinematics last evaluated.
  void addBodyLoads(double t, const Vec& z, const std::vector<int>& modes, Vec& Q) const;
  /// Energy stored in the elements' compliances (J).
  double potentialEnergy(double t, const Vec& z, const std::vector<int>& modes) const;
  void linearize(double t, const Vec& z, const std::vector<int>& modes, const Vec* external, Linearization& out);

  /// The inertia-weighted system over the speed states and the given rows of l:
  /// K = [M_s R^T; Psi 0], b = [f_s; gamma] (speed states first, in speedStates() order).
  void speedSystem(const Linearization& l, const std::vector<int>& rows, Mat& K, Vec& b) const;
  /// The speed states (inertia > 0), in order.
  const std::vector<int>& speedStates() const { return speedStates_; }
  /// Context for element queries (switching functions, channels).
  PowertrainContext context(double t, const Vec& z, const std::vector<int>& modes, const Vec* lambda,
                            const Vec* zdot, const Vec* external) const;

 private:
  const Model& model_;
  const KinematicsView* bodies_ = nullptr;
  int nv_ = 0;
  bool hasCoupling_ = false;
  bool loadsBodies_ = false;
  int nz_ = 0, nRows_ = 0;
  Vec inertia_;
  std::vector<int> speedStates_;  // indices of states with inertia
  Linearization lin_;
  // Scratch of project(), reused so the evaluation path does not allocate.
  struct ProjectScratch {
    std::vector<int> rows;
    Mat P, PM, PMP;
    Vec g, Minv, y, Pty;
    Eigen::PartialPivLU<Mat> lu;
  } ps_;
};

}  // namespace odyn
