#pragma once
// Reading YAML model files (docs/model-format.md) into a finalized Model. This header does
// not expose yaml-cpp; the reader lives in its own library target (odyn_modelfile).
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "odyn/integrators/Scenario.h"  // defaultTolerance()
#include "odyn/io/ManeuverReport.h"
#include "odyn/system/Model.h"

namespace odyn {

/// The run settings a model file may carry (the command line overrides them).
struct SimulationSettings {
  std::string integrator = "pece";  ///< pece, ida, ida-dense, fixed
  double fixedStep = 1e-3;          ///< s, the fixed-step integrator's step
  double tEnd = 1.0;                ///< s
  double outputInterval = 0.01;     ///< s
  /// 0 when the file does not say: each integrator's default then (defaultTolerance()).
  double rtol = 0, atol = 0;
  /// Static equilibrium before the dynamic run (a vehicle settles on its tires, it does
  /// not drop); directions without restoring force are left as they are.
  bool settle = false;
  /// Start moving at this speed along global x (m/s), wheels rolling without slip.
  double initialSpeed = 0.0;
  double maxStep = INFINITY;   ///< s, the integrators' largest step
  double initialStep = 0.0;    ///< s, 0: the integrator chooses
  double maxWallTime = 0.0;    ///< s of wall-clock time before the run is stopped (0: no limit)
};

/// The default rtol = atol of an integrator ("pece", "ida", "ida-dense"): the tolerance at
/// which a long conservative run stays within 1e-2 (the A01 pendulum over 2000 s: PECE at
/// 1e-9 is 1.1e-3 m off on a 1 m link, IDA at 1e-10 2.6e-3 m; at the former common default
/// 1e-8 they were 3.6e-2 and 0.17 m off; docs/integrators.md).

struct LoadedModel {
  std::string name;
  std::unique_ptr<Model> model;
  SimulationSettings simulation;
  /// The inputs the file declares ({input: name} in place of a function of time), by name;
  /// one input may drive several elements.
  using Inputs = std::map<std::string, std::shared_ptr<ExternalInput>>;
  Inputs inputs;
  /// What is legal but probably wrong: a format version newer than this reader's, the
  /// elements' Model::dataWarnings(). Printed by the CLI and kept in the run summary.
  std::vector<std::string> warnings;
  /// The maneuvers whose metrics a run reports (the file's `metrics:` list).
  std::vector<ManeuverMetricSpec> metrics;
};

/// The model-file format version this reader writes and reads (the top-level key `odyn`).
inline constexpr int kModelFormatVersion = 1;

/// A "element.key=value" override applied to the file before it is read.
struct ParameterOverride {
  std::string element, key, value;
  /// Parses "element.key=value"; throws std::invalid_argument otherwise.
  static ParameterOverride parse(const std::string& text);
};

/// A numeric key of a named element (after parts are composed), as --set can change it;
/// a list of numbers has the value "[a, b, c]".
struct ModelParameter {
  std::string element, key, value;
};
/// Every numeric parameter of the file's named elements and of its simulation settings.
std::vector<ModelParameter> listParameters(const std::string& path, const std::vector<ParameterOverride>& overrides = {});

/// Reads, validates and builds a model. Throws InputError (file, line, column, element and
/// what is wrong) for anything malformed, including element data the model rejects.
LoadedModel loadModelFile(const std::string& path, const std::vector<ParameterOverride>& overrides = {});

}  // namespace odyn
