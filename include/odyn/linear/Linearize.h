#pragma once
// odyn::linearize: the model's state equations linearized at a state (a static equilibrium,
// a point of a run) by central differences of the coordinate-partitioned ODE the PECE
// integrator integrates: each column of A is the rate's change along one independent
// direction of the constraint manifold, the dependent coordinates and the powertrain's
// dependent speeds recovered by the same projection the integrator uses. The modes
// (clutch slipping or locked, ...) are frozen at the operating point's.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "odyn/linear/LinearModel.h"
#include "odyn/math/TimeFunction.h"
#include "odyn/system/Model.h"
#include "odyn/system/State.h"

namespace odyn {

struct LinearizationOptions {
  /// Inputs (model inputs, by name) for B and D; empty: every input given.
  std::vector<std::string> inputs;
  /// Result channels (system/Channels.h names) for C and D; empty: none.
  std::vector<std::string> outputs;
  /// Central-difference step relative to max(1, |value|) of each state and input. 1e-5
  /// keeps the truncation error (h^2) and the projection's error (1e-13 / h) near 1e-9.
  double relativeStep = 1e-5;
  /// Keep powertrain states nothing depends on (energy meters, heat, fuel and work
  /// integrals): their columns of A and C are zero, each adds only a zero eigenvalue.
  bool keepIntegrals = false;
};

/// The model (finalized) linearized at `state` (consistent, or close: it is projected onto
/// the constraints first). `inputs` are the model's inputs (LoadedModel::inputs); their
/// current values are the operating point's. Throws ModelError for an unknown input or
/// output, AnalysisError when the state has no consistent neighbourhood (a singular
/// constraint Jacobian) or the rates cannot be evaluated there. Linearizing twice gives
/// bitwise the same matrices.
LinearModel linearize(const Model& model, const State& state,
                      const std::map<std::string, std::shared_ptr<ExternalInput>>& inputs = {},
                      const LinearizationOptions& options = {});

}  // namespace odyn
