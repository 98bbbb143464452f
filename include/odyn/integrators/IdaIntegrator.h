#pragma once
// SUNDIALS IDA (variable-order BDF, Hindmarsh et al. 2005) on the multibody DAE in r-p
// coordinates, y = [q; v; lambda (; mu)]:
//   stabilized index 2 (Gear, Gupta & Leimkuhler 1985):
//     qdot - T(q) v - G(q)^T mu = 0,  M vdot + Phi_q^T lambda - Q = 0,
//     Phi_q v - nu = 0,               Phi(q, t) = 0;
//   index 3: qdot - T(q) v = 0, M vdot + Phi_q^T lambda - Q = 0, Phi(q, t) = 0.
// lambda and mu are algebraic and left out of the error test. Linear algebra: dense (IDA's
// difference-quotient Jacobian) or sparse CSC with KLU (the blocks that are linear in
// qdot, vdot, lambda, mu written analytically; the q and v columns by finite differences
// over structurally independent column groups, computed once from the model's topology).
#include "odyn/integrators/Integrator.h"

namespace odyn {

enum class DaeFormulation { StabilizedIndex2, Index3 };

class IdaIntegrator final : public Integrator {
 public:
  IdaIntegrator(const IntegratorOptions& options = {}, LinearAlgebra linearAlgebra = LinearAlgebra::Sparse,
                DaeFormulation formulation = DaeFormulation::StabilizedIndex2)
      : opt_(options), la_(linearAlgebra), form_(formulation) {}
  std::string name() const override { return "ida"; }
  RunResult run(DynamicSystem& system, State& state, double tEnd, double outputInterval,
                OutputSink* sink, const std::vector<EventFunction*>& events) override;

 private:
  IntegratorOptions opt_;
  LinearAlgebra la_;
  DaeFormulation form_;
};

}  // namespace odyn
