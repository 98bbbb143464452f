#pragma once
// Exporting a model file as an FMI 2.0 co-simulation FMU (docs/hil.md): the model's
// declared inputs become FMU inputs, every result channel an output, every numeric scalar
// of a named element a parameter fixed before initialisation; the model file with every
// part, URDF and TIR file it reads goes into resources/, odyn's FMU binary into
// binaries/linux64/.
#include <string>
#include <vector>

#include "odyn/fmi/FmuManifest.h"
#include "odyn/io/ModelFile.h"

namespace odyn {

struct FmuExportOptions {
  std::vector<ParameterOverride> overrides;  ///< applied to the file, baked into the FMU
  std::string integrator;                    ///< "" : the file's
  double rtol = 0, atol = 0;                 ///< 0: the file's, else the integrator's default
  double fixedStep = 0;                      ///< s, the fixed-step integrator's step (0: the file's)
  std::string binary;                        ///< odyn's FMU binary (odyn_fmu2.so)
};

struct FmuExportReport {
  FmuManifest manifest;
  std::vector<std::string> resources;  ///< paths inside resources/
};

/// Writes `fmuPath`. Throws InputError for a model that does not load, ModelError for
/// names an FMU cannot hold apart, OutputError when the FMU cannot be written.
FmuExportReport exportFmu(const std::string& modelPath, const std::string& fmuPath, const FmuExportOptions& options);

/// modelDescription.xml of a manifest (FMI 2.0 co-simulation).
std::string modelDescriptionXml(const FmuManifest& manifest, const std::string& modelName);

}  // namespace odyn
