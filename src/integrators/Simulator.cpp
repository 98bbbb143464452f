#include "odyn/integrators/Simulator.h"

#include <cmath>

#include "odyn/core/Error.h"

namespace odyn {

Simulator::Simulator(const Model& model, Inputs inputs, SimulatorOptions options)
    : model_(model), inputs_(std::move(inputs)), options_(std::move(options)), channels_(model) {
  if (!model_.finalized()) throw Error("the simulator needs a finalized model");
  for (const auto& [name, in] : inputs_)
    if (!in) throw ModelError("input", name, "is not connected to the model");
  for (const auto& [name, value] : options_.initialInputs) {
    inputNamed(name);
    if (!std::isfinite(value)) throw ModelError("input", name, "initial value must be finite, got " + std::to_string(value));
  }
  IntegratorOptions& o = options_.integration;
  if (o.rtol == 0) o.rtol = defaultTolerance(options_.integrator);
  if (o.atol == 0) o.atol = defaultTolerance(options_.integrator);
  integrator_ = makeIntegrator(options_.integrator, o);
  system_ = std::make_unique<DynamicSystem>(model_, LinearAlgebra::Sparse);
  reset();
}

std::vector<std::string> Simulator::inputNames() const {
  std::vector<std::string> names;
  for (const auto& entry : inputs_) names.push_back(entry.first);
  return names;
}

const ExternalInput& Simulator::inputNamed(const std::string& name) const {
  const auto it = inputs_.find(name);
  if (it == inputs_.end()) {
    std::string known;
    for (const auto& entry : inputs_) known += (known.empty() ? "" : ", ") + entry.first;
    throw ModelError("input", name, "does not exist (the model's inputs: " + (known.empty() ? "none" : known) + ")");
  }
  return *it->second;
}

void Simulator::setInput(const std::string& name, double value) {
  inputNamed(name);
  if (!std::isfinite(value)) throw ModelError("input", name, "value must be finite, got " + std::to_string(value));
  inputs_.at(name)->set(value);
  valuesFresh_ = false;
}

double Simulator::input(const std::string& name) const { return inputNamed(name).value(state_.t); }

int Simulator::outputIndex(const std::string& name) const {
  const int k = channels_.find(name);
  if (k < 0) throw ModelError("output", name, "is not a channel of the model (see `odyn info MODEL`)");
  return k;
}

double Simulator::output(int k) {
  if (k < 0 || k >= static_cast<int>(outputs().size()))
    throw ModelError("output", std::to_string(k), "index out of range");
  if (!valuesFresh_) {
    channels_.evaluate(state_, *system_, values_);
    valuesFresh_ = true;
  }
  return values_[static_cast<std::size_t>(k)];
}

void Simulator::doStep(double h) {
  if (!(h > 0) || !std::isfinite(h)) throw Error("doStep: the step must be positive and finite, got " + std::to_string(h));
  valuesFresh_ = false;
  const double tEnd = state_.t + h;
  const RunResult r = integrator_->run(*system_, state_, tEnd, h, nullptr, {});
  stats_.addWork(r.stats);
  stats_.addOutcome(r.stats);
  stats_.singularSolves += r.stats.singularSolves;
  if (!r.completed) throw AnalysisError("step from t = " + std::to_string(tEnd - h) + " s failed: " + r.message);
}

Simulator::Snapshot Simulator::save() const {
  Snapshot s{state_, {}};
  for (const auto& [name, in] : inputs_) s.inputs[name] = in->value(state_.t);
  return s;
}

void Simulator::restore(const Snapshot& snapshot) {
  const State& x = snapshot.state;
  if (x.q.size() != model_.numCoordinates() || x.v.size() != model_.numVelocities() ||
      x.z.size() != model_.numPowertrainStates() || static_cast<int>(x.modes.size()) != model_.numModes())
    throw Error("restore: the snapshot is of another model (its state has other sizes)");
  for (const auto& [name, value] : snapshot.inputs) {  // all checked before anything changes
    inputNamed(name);
    if (!std::isfinite(value)) throw ModelError("input", name, "value must be finite, got " + std::to_string(value));
  }
  for (const auto& [name, value] : snapshot.inputs) setInput(name, value);
  state_ = snapshot.state;
  selectRowsAtState();
  valuesFresh_ = false;
}

// The system's modes and independent rows for the current state, as an integrator sets
// them when it starts: outputs read before the first step (or after a restore) need them.
void Simulator::selectRowsAtState() {
  system_->setModes(state_.modes);
  system_->selectIndependentRows(state_.t, state_.q);
}

void Simulator::reset() {
  for (auto& [name, in] : inputs_) {
    const auto given = options_.initialInputs.find(name);
    in->set(given != options_.initialInputs.end() ? given->second : in->initial());
  }
  state_ = model_.initialState();
  prepareStart(model_, state_, options_.start);
  selectRowsAtState();
  stats_ = IntegratorStats{};
  valuesFresh_ = false;
}

}  // namespace odyn
