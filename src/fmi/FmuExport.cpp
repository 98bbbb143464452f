#include "odyn/core/MarkupEscape.h"
#include "odyn/fmi/FmuExport.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "odyn/core/Error.h"
#include "odyn/core/InputFile.h"
#include "FmiText.h"
#include "odyn/fmi/ZipWriter.h"
#include "odyn/system/Channels.h"
#include "odyn/version.h"

namespace odyn {

namespace fs = std::filesystem;

namespace {


// A C identifier from the model's name (the FMU binary's file name and modelIdentifier).
std::string identifierOf(const std::string& name) {
  std::string id;
  for (const char c : name) id += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (id.empty() || !std::isalpha(static_cast<unsigned char>(id.front()))) id = "odyn_" + id;
  return id;
}

// FNV-1a, 64 bits, with two offset bases: 128 bits of digest for the GUID, which changes
// with any variable, setting or resource byte.
std::string guidOf(const std::string& text) {
  std::uint64_t a = 14695981039346656037ull, b = 0x84222325cbf29ce4ull;
  for (const char c : text) {
    a = (a ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    b = (b ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, "{%08x-%04x-%04x-%04x-%012llx}", static_cast<unsigned>(a >> 32),
                static_cast<unsigned>((a >> 16) & 0xffff), static_cast<unsigned>(a & 0xffff),
                static_cast<unsigned>(b >> 48), static_cast<unsigned long long>(b & 0xffffffffffffull));
  return buf;
}

// The model's variables: its inputs, every channel but time, the numeric scalars of its
// named elements (never the simulation settings: the importer drives the run).
std::vector<FmuVariable> variablesOf(const std::string& modelPath, const LoadedModel& lm,
                                     const std::vector<ParameterOverride>& overrides) {
  std::vector<FmuVariable> vars;
  for (const auto& [name, in] : lm.inputs) vars.push_back({FmuVariable::Kind::Input, name, "", in->initial()});
  const ChannelSet channels(*lm.model);
  for (const Channel& c : channels.channels())
    if (c.name != "time") vars.push_back({FmuVariable::Kind::Output, c.name, c.unit, 0.0});
  for (const ModelParameter& p : listParameters(modelPath, overrides)) {
    if (p.element == "simulation" || p.value.empty() || p.value.front() == '[') continue;
    if (p.element.find('.') != std::string::npos) continue;  // not addressable as element.key
    double x = 0;
    std::size_t used = 0;
    try {
      x = std::stod(p.value, &used);
    } catch (const std::exception&) {
      continue;  // a YAML number stod does not read (".inf"): not offered as a parameter
    }
    if (used != p.value.size() || !std::isfinite(x)) continue;
    vars.push_back({FmuVariable::Kind::Parameter, p.element + "." + p.key, "", x});
  }
  std::set<std::string> seen;
  for (const FmuVariable& v : vars)
    if (!seen.insert(v.name).second)
      throw ModelError("FMU variable", v.name, "is the name of two variables (an input, channel or parameter)");
  return vars;
}

// The deepest folder that holds every file read: resources/ keeps their relative layout,
// so the model file's relative references to its parts and tire files still hold.
fs::path commonRoot(const std::vector<std::string>& files) {
  fs::path root = fs::path(files.front()).parent_path();
  for (const std::string& f : files) {
    const fs::path p = fs::path(f).parent_path();
    while (!root.empty() && std::mismatch(root.begin(), root.end(), p.begin(), p.end()).first != root.end())
      root = root.parent_path();
  }
  return root;
}

}  // namespace

std::string modelDescriptionXml(const FmuManifest& m, const std::string& modelName) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"" << markupEscaped(modelName) << "\" guid=\"" << m.guid
    << "\" description=\"odyn model " << markupEscaped(modelName) << " (vehicle multibody and powertrain)\""
    << " generationTool=\"odyn " << ODYN_VERSION << "\" variableNamingConvention=\"flat\" numberOfEventIndicators=\"0\">\n"
    << "  <CoSimulation modelIdentifier=\"" << m.modelIdentifier << "\" needsExecutionTool=\"false\""
    << " canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"false\" maxOutputDerivativeOrder=\"0\""
    << " canRunAsynchronuously=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\""
    << " canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\""
    << " providesDirectionalDerivative=\"false\"/>\n";
  std::set<std::string> units;
  for (const FmuVariable& v : m.variables)
    if (!v.unit.empty() && v.unit != "-") units.insert(v.unit);
  if (!units.empty()) {  // the schema wants at least one Unit in UnitDefinitions
    x << "  <UnitDefinitions>\n";
    for (const std::string& u : units) x << "    <Unit name=\"" << markupEscaped(u) << "\"/>\n";
    x << "  </UnitDefinitions>\n";
  }
  x << "  <LogCategories>\n    <Category name=\"logStatusError\" description=\"a call failed\"/>\n"
    << "    <Category name=\"logStatusWarning\" description=\"a warning of the integrator\"/>\n  </LogCategories>\n"
    << "  <DefaultExperiment startTime=\"0\" stopTime=\"" << exactText(m.stopTime) << "\" stepSize=\"" << exactText(m.stepSize)
    << "\"/>\n  <ModelVariables>\n";
  std::vector<std::size_t> outputs;
  for (std::size_t k = 0; k < m.variables.size(); ++k) {
    const FmuVariable& v = m.variables[k];
    const std::string unit = v.unit.empty() || v.unit == "-" ? "" : " unit=\"" + markupEscaped(v.unit) + "\"";
    x << "    <ScalarVariable name=\"" << markupEscaped(v.name) << "\" valueReference=\"" << k << "\"";
    if (v.kind == FmuVariable::Kind::Input)
      x << " causality=\"input\" variability=\"continuous\" description=\"input of the model file\">\n      <Real start=\""
        << exactText(v.start) << "\"" << unit << "/>\n";
    else if (v.kind == FmuVariable::Kind::Parameter)
      x << " causality=\"parameter\" variability=\"fixed\" initial=\"exact\" description=\"model-file parameter\">\n"
        << "      <Real start=\"" << exactText(v.start) << "\"" << unit << "/>\n";
    else {
      x << " causality=\"output\" variability=\"continuous\" initial=\"calculated\">\n      <Real" << unit << "/>\n";
      outputs.push_back(k + 1);
    }
    x << "    </ScalarVariable>\n";
  }
  x << "  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n";
  for (const std::size_t i : outputs) x << "      <Unknown index=\"" << i << "\"/>\n";
  x << "    </Outputs>\n    <InitialUnknowns>\n";
  for (const std::size_t i : outputs) x << "      <Unknown index=\"" << i << "\"/>\n";
  x << "    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n";
  return x.str();
}

FmuExportReport exportFmu(const std::string& modelPath, const std::string& fmuPath, const FmuExportOptions& o) {
  FmuExportReport report;
  FmuManifest& m = report.manifest;
  std::vector<std::string> files;
  LoadedModel lm;
  {
    InputFileRecorder recorder;
    lm = loadModelFile(modelPath, o.overrides);
    files = recorder.files();
  }
  m.modelName = lm.name;
  m.modelIdentifier = identifierOf(lm.name);
  m.overrides = o.overrides;
  m.integrator = o.integrator.empty() ? lm.simulation.integrator : o.integrator;
  m.rtol = o.rtol > 0 ? o.rtol : lm.simulation.rtol;
  m.atol = o.atol > 0 ? o.atol : lm.simulation.atol;
  m.maxStep = std::isfinite(lm.simulation.maxStep) ? lm.simulation.maxStep : 0.0;
  m.fixedStep = o.fixedStep > 0 ? o.fixedStep : lm.simulation.fixedStep;
  m.settle = lm.simulation.settle;
  m.initialSpeed = lm.simulation.initialSpeed;
  m.stopTime = lm.simulation.tEnd;
  m.stepSize = lm.simulation.outputInterval;
  m.variables = variablesOf(modelPath, lm, o.overrides);
  const fs::path root = commonRoot(files);
  std::string digest;
  std::vector<std::pair<std::string, std::string>> resources;
  for (const std::string& f : files) {
    const std::string rel = fs::path(f).lexically_relative(root).generic_string();
    resources.emplace_back(rel, fileBytes(f, "the file"));
    digest += rel + '\n' + resources.back().second;
    if (fs::path(f) == fs::absolute(modelPath).lexically_normal()) m.modelFile = rel;
  }
  if (m.modelFile.empty()) throw Error("export-fmu: the model file was not among the files read");
  if (o.binary.empty() || !fs::is_regular_file(o.binary))
    throw OutputError("the FMU binary '" + o.binary + "' does not exist (build the target odyn_fmu2, or give --fmu-binary)");
  const std::string binary = fileBytes(o.binary, "the FMU binary");
  m.guid = guidOf(m.toText() + digest + binary);
  ZipWriter zip(fmuPath);
  zip.add("modelDescription.xml", modelDescriptionXml(m, lm.name));
  zip.add("binaries/linux64/" + m.modelIdentifier + ".so", binary);
  zip.add("resources/odyn-fmu.manifest", m.toText());
  for (const auto& [rel, bytes] : resources) {
    zip.add("resources/" + rel, bytes);
    report.resources.push_back(rel);
  }
  zip.finish();
  return report;
}

}  // namespace odyn
