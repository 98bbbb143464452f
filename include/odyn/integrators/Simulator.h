#pragma once
// Simulator: the stepping API (issue 13), for co-simulation and hardware in the loop. It owns
// a run of a model: named inputs set between communication steps and held constant over
// each (zero-order hold), doStep(h) to advance, named outputs (every result channel of
// system/Channels.h) at the current time, and snapshots to branch a run or to restore it.
//
// Each communication step is one integrator run from the current state, so a change of an
// input is a restart, never a discontinuity inside a step; PECE and IDA both work. A state
// and the inputs determine everything after them: restoring a snapshot and stepping again
// reproduces the steps after it bitwise with PECE and IDA. The fixed-step integrator also
// carries its Jacobian from one step to the next (a warm start); after a restore it starts
// cold, and the steps agree to about 1e-7, not bitwise.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "odyn/integrators/Scenario.h"
#include "odyn/math/TimeFunction.h"
#include "odyn/system/Channels.h"

namespace odyn {

struct SimulatorOptions {
  std::string integrator = "pece";  ///< pece, ida, ida-dense, fixed (integration.fixedStep)
  IntegratorOptions integration;    ///< rtol, atol, step limits (rtol = atol = 0: the integrator's default)
  StartOptions start;               ///< settle, rolling start before t = 0
  /// Inputs' values at the start, where not their declared initial ones: the start (a
  /// static equilibrium) is prepared with them, and reset() returns to them.
  std::map<std::string, double> initialInputs;
};

class Simulator {
 public:
  using Inputs = std::map<std::string, std::shared_ptr<ExternalInput>>;
  /// The model must be finalized and outlive the simulator; `inputs` are the ones it reads
  /// (a model file's LoadedModel::inputs).
  Simulator(const Model& model, Inputs inputs, SimulatorOptions options = {});

  double time() const { return state_.t; }
  const State& state() const { return state_; }

  std::vector<std::string> inputNames() const;
  /// Sets an input for the following steps; throws ModelError for an unknown name or a
  /// non-finite value.
  void setInput(const std::string& name, double value);
  double input(const std::string& name) const;

  const std::vector<Channel>& outputs() const { return channels_.channels(); }
  /// The index of an output channel; throws ModelError if there is none of that name.
  int outputIndex(const std::string& name) const;
  /// The value of output k (or named) at the current time.
  double output(int k);
  double output(const std::string& name) { return output(outputIndex(name)); }

  /// Advances from time() to time() + h. Throws AnalysisError with the integrator's reason
  /// when the step fails; the state is then the last one reached.
  void doStep(double h);

  /// Everything a later run depends on: the state and the inputs' values.
  struct Snapshot {
    State state;
    std::map<std::string, double> inputs;
  };
  Snapshot save() const;
  void restore(const Snapshot& snapshot);
  /// Back to the start: the model's initial state prepared as the options ask, inputs at
  /// their initial values (the options' initialInputs where given).
  void reset();

  /// Statistics summed over all steps since the start or the last reset.
  const IntegratorStats& statistics() const { return stats_; }

 private:
  const ExternalInput& inputNamed(const std::string& name) const;
  void selectRowsAtState();
  const Model& model_;
  Inputs inputs_;
  SimulatorOptions options_;
  std::unique_ptr<DynamicSystem> system_;
  std::unique_ptr<Integrator> integrator_;
  ChannelSet channels_;
  State state_;
  IntegratorStats stats_;
  std::vector<double> values_;
  bool valuesFresh_ = false;
};

}  // namespace odyn
