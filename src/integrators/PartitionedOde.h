#pragma once
// Private to the integrators (PECE and the fixed-step one): the multibody-powertrain DAE as
// an ODE in y = [q; qdot; z] under a coordinate partition. f(t, y) projects y onto the
// constraints (the dependent coordinates from the independent ones), solves eq. 7 and the
// powertrain's eq. 8, and maps the accelerations to r-p form. The projected state of the
// last evaluation is kept (q, qd, v, z): an integrator takes the accepted point from it.
#include <string>

#include "CoordinatePartition.h"
#include "odyn/core/Error.h"
#include "odyn/system/DynamicSystem.h"

namespace odyn {

class PartitionedOde {
 public:
  PartitionedOde(DynamicSystem& sys, CoordinatePartition& part, IntegratorStats& stats)
      : sys_(sys), part_(part), stats_(stats), nq_(sys.model().numCoordinates()), nz_(sys.nz()) {
    q.resize(nq_);
    qd.resize(nq_);
    z.resize(nz_);
  }

  int size() const { return 2 * nq_ + nz_; }

  /// f(t, y); false (with lastFailure saying why) when y has no consistent state or the
  /// rates cannot be evaluated there. Non-finite element output throws NonFiniteError.
  bool evaluate(double t, const Vec& y, Vec& f) {
    ++stats_.functionEvaluations;
    if (!y.allFinite()) {
      lastFailure = "the integrated state is not finite";
      return false;
    }
    if (!part_.project(t, y, q, qd)) {
      lastFailure = "the dependent coordinates could not be recovered";
      return false;
    }
    z = y.tail(nz_);
    try {
      sys_.vFromQdot(q, qd, v);
      if (nz_ > 0) sys_.projectPowertrain(t, q, v, z);
      sys_.rates(t, q, v, z, vdot_, lambda_, zdot_, lambdaPt_);
    } catch (const NonFiniteError&) {
      throw;  // bad data: no smaller step helps
    } catch (const AnalysisError& e) {
      lastFailure = e.what();
      return false;
    }
    f.resize(size());
    if (nq_ > 0) {
      sys_.qddotFromVdot(q, v, vdot_, qdd_);
      f.head(nq_) = qd;
      f.segment(nq_, nq_) = qdd_;
    }
    if (nz_ > 0) f.tail(nz_) = zdot_;
    return true;
  }

  Vec q, qd, v, z;          ///< the projected state of the last evaluation (or projection)
  std::string lastFailure;  ///< why the last evaluation failed

 private:
  DynamicSystem& sys_;
  CoordinatePartition& part_;
  IntegratorStats& stats_;
  const int nq_, nz_;
  Vec vdot_, lambda_, qdd_, zdot_, lambdaPt_;
};

}  // namespace odyn
