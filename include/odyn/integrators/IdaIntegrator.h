#pragma once
// SUNDIALS IDA (variable-order BDF, Hindmarsh et al. 2005) driving the system's DAE
// (DaeSystem.h: residual, Jacobian pattern and colouring). The multipliers are algebraic
// and left out of the error test. Linear algebra: dense (IDA's difference-quotient
// Jacobian) or sparse CSC with KLU (the DAE's own Jacobian). A dead-centre position, where
// IDA's Newton iteration cannot converge, is passed by coordinate partitioning (PECE).
#include "odyn/integrators/Integrator.h"
#include "odyn/system/DaeSystem.h"

namespace odyn {

class IdaIntegrator final : public Integrator {
 public:
  IdaIntegrator(const IntegratorOptions& options = {}, LinearAlgebra linearAlgebra = LinearAlgebra::Sparse)
      : opt_(options), la_(linearAlgebra) {}
  std::string name() const override { return "ida"; }
  RunResult run(DynamicSystem& system, State& state, double tEnd, double outputInterval,
                OutputSink* sink, const std::vector<EventFunction*>& events) override;

 private:
  IntegratorOptions opt_;
  LinearAlgebra la_;
};

}  // namespace odyn
