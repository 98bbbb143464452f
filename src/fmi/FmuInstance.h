#pragma once
// FmuInstance: one instance of an odyn FMU behind the fmi2 C functions (Fmi2Functions.cpp).
// It reads the manifest from the resources, keeps the values of inputs and parameters the
// importer sets, loads the model with the parameters as overrides when it is first needed
// (an output read during initialisation, or the end of initialisation), and steps it with
// the Simulator. Every failure is an exception the C layer turns into fmi2Error and a log
// message.
#include <memory>
#include <string>
#include <vector>

#include "odyn/fmi/Fmi2Api.h"
#include "odyn/fmi/FmuManifest.h"
#include "odyn/integrators/Simulator.h"
#include "odyn/io/ModelFile.h"

namespace odyn {

class FmuInstance {
 public:
  FmuInstance(std::string instanceName, const std::string& guid, const std::string& resourceLocation,
              const fmi2CallbackFunctions* callbacks, bool loggingOn);

  void setLogging(bool on) { logging_ = on; }
  void setupExperiment(bool toleranceDefined, double tolerance, double startTime);
  void enterInitialization();
  void exitInitialization();
  void terminate();
  void reset();

  void getReal(const fmi2ValueReference vr[], std::size_t n, double values[]);
  void setReal(const fmi2ValueReference vr[], std::size_t n, const double values[]);
  void doStep(double currentCommunicationPoint, double h);
  double time() const { return simulator_ ? simulator_->time() : 0.0; }

  Simulator::Snapshot save();
  void restore(const Simulator::Snapshot& snapshot);
  static std::string serialize(const Simulator::Snapshot& snapshot);
  static Simulator::Snapshot deserialize(const char* bytes, std::size_t size);

  /// Reports to the importer's logger (errors always, the rest when logging is on).
  void log(fmi2Status status, const char* category, const std::string& message) const;

 private:
  enum class Phase { Instantiated, Initialization, Stepping, Terminated };
  Simulator& simulator();
  const FmuVariable& variable(fmi2ValueReference vr) const;

  std::string name_;
  std::string resources_;
  FmuManifest manifest_;
  fmi2CallbackLogger logger_ = nullptr;
  fmi2ComponentEnvironment environment_ = nullptr;
  bool logging_ = false;
  Phase phase_ = Phase::Instantiated;
  double rtol_ = 0;
  std::vector<double> values_;  ///< inputs and parameters, by value reference
  bool parametersChanged_ = false;
  LoadedModel model_;
  std::unique_ptr<Simulator> simulator_;
  std::vector<int> channel_;  ///< per value reference, the output's channel index (-1: not an output)
};

}  // namespace odyn
