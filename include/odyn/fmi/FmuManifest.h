#pragma once
// FmuManifest: what an exported FMU is, shared by the exporter (which writes it beside the
// model in resources/ and writes modelDescription.xml from it) and the FMU's binary (which
// reads it at fmi2Instantiate): the model file, the overrides baked in at export, the
// integrator, and every variable with its value reference, in modelDescription order.
#include <string>
#include <vector>

#include "odyn/io/ModelFile.h"

namespace odyn {

struct FmuVariable {
  enum class Kind { Input, Output, Parameter };
  Kind kind = Kind::Output;
  std::string name;  ///< input name, channel name or "element.key"
  std::string unit;  ///< "" when none
  double start = 0;  ///< inputs and parameters: the value before the importer sets one
};

struct FmuManifest {
  std::string guid;
  std::string modelName;
  std::string modelIdentifier;
  std::string modelFile;  ///< relative to resources/
  std::vector<ParameterOverride> overrides;
  std::string integrator = "pece";
  double rtol = 0, atol = 0;  ///< 0: the integrator's default
  double maxStep = 0;         ///< 0: none
  double fixedStep = 1e-3;    ///< s, the fixed-step integrator's step
  bool settle = false;        ///< static equilibrium before t = 0 (the file's setting)
  double initialSpeed = 0;    ///< m/s, a rolling start (the file's setting)
  double stopTime = 1, stepSize = 0.01;
  std::vector<FmuVariable> variables;  ///< value reference = position in this list

  /// A line-based text form ("key value" lines, one per variable), written and read back
  /// exactly (numbers with 17 significant digits).
  std::string toText() const;
  /// Throws InputError naming `path` and the line for anything malformed.
  static FmuManifest fromText(const std::string& text, const std::string& path);
};

}  // namespace odyn
