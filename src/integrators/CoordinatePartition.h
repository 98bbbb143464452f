#pragma once
// Private to the integrators (PECE, the fixed-step one) and the linearization: the
// coordinate partitioning of Wehage & Haug (1982) over y = [q; qdot].
//
// Generalized coordinate partitioning. The integrator's history is kept for all of y = [q; qdot],
// but only the independent components w, wdot are error-controlled and taken as
// integrated; the dependent ones are recomputed from the constraints at every evaluation,
// the integrated values serving as Newton's starting guess. A re-partition then only
// changes the error mask and the projection, so the integrator keeps its order and step
// (DADS restarts at order 1 instead).
//
// Two implementations of one contract (issue 12): DensePartition, the full-pivot LU of the
// dense Jacobian, whose cost grows with the cube of the coordinates, and SparsePartition,
// the sparse LU of Phi_q^T with partial pivoting, whose cost grows with the nonzeros. Small
// models (at most kDensePartitionEntries entries of Phi_q: the coupled car has 5005, the N = 10
// crank chain about 22 000) keep the
// dense one: at a dead-centre pose its global choice of pivots is the one the singular-pose
// tests were validated with, and there partial pivoting's different rounding can make a
// pass that starts close to the pose take the other assembly branch. Larger models take the
// sparse one, linear in their size (docs/performance.md).
#include <memory>
#include <string>
#include <vector>

#include "DensePartition.h"
#include "SparsePartition.h"

namespace odyn {

class CoordinatePartition {
 public:
  CoordinatePartition(DynamicSystem& sys, IntegratorStats& stats, PartitionAlgebra algebra = PartitionAlgebra::Automatic)
      : sys_(sys), stats_(stats), algebra_(algebra) {}

  /// Splits q at (t, q) into dependent and independent coordinates. The first choice
  /// decides the implementation, from the size of Phi_q over the rows then active.
  void choose(double t, const Vec& q) {
    if (!dense_ && !sparse_) {
      const long entries = static_cast<long>(sys_.nPositionRows()) * sys_.nq();
      if (algebra_ == PartitionAlgebra::Sparse || (algebra_ == PartitionAlgebra::Automatic && entries > kDensePartitionEntries))
        sparse_ = std::make_unique<SparsePartition>(sys_, stats_);
      else
        dense_ = std::make_unique<DensePartition>(sys_, stats_);
      if (tolerance_ > 0) setPositionTolerance(tolerance_);
    }
    sparse_ ? sparse_->choose(t, q) : dense_->choose(t, q);
  }
  /// Error mask over y = [q; qdot; z]: the independent coordinates and every powertrain state.
  std::vector<char> errorMask(int nz) const { return sparse_ ? sparse_->errorMask(nz) : dense_->errorMask(nz); }
  /// Projects y onto the constraints (q, qd); false when Newton fails or the block is singular.
  bool project(double t, const Vec& y, Vec& q, Vec& qd, bool probe = false) {
    return sparse_ ? sparse_->project(t, y, q, qd, probe) : dense_->project(t, y, q, qd, probe);
  }
  /// After an accepted step: flags a re-partition when the dependent block has degraded.
  void checkConditioning() { sparse_ ? sparse_->checkConditioning() : dense_->checkConditioning(); }
  bool needRepartition() const { return sparse_ ? sparse_->needRepartition() : dense_->needRepartition(); }
  /// Which coordinates of q are independent (1) and which are recovered from them (0).
  const std::vector<char>& independent() const { return sparse_ ? sparse_->independent() : dense_->independent(); }
  void setPositionTolerance(double tolerance) {
    tolerance_ = tolerance;
    if (sparse_) sparse_->setPositionTolerance(tolerance);
    if (dense_) dense_->setPositionTolerance(tolerance);
  }
  /// Reciprocal condition estimate of the dependent block at the last projection.
  double lastRcond() const { return sparse_ ? sparse_->lastRcond() : dense_->lastRcond(); }
  std::string diagnose(double t, const Vec& q, const std::string& what) {
    return sparse_ ? sparse_->diagnose(t, q, what) : dense_->diagnose(t, q, what);
  }
  bool isSparse() const { return sparse_ != nullptr; }

 private:
  DynamicSystem& sys_;
  IntegratorStats& stats_;
  PartitionAlgebra algebra_;
  double tolerance_ = 0;  ///< a tolerance set before the first choice
  std::unique_ptr<DensePartition> dense_;
  std::unique_ptr<SparsePartition> sparse_;
};

}  // namespace odyn
