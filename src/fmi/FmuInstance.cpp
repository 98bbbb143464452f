#include "FmuInstance.h"

#include "FmiText.h"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "odyn/core/Error.h"

namespace odyn {

namespace {

constexpr const char* kManifestName = "odyn-fmu.manifest";

// The folder of a file: URI (RFC 8089: "file:///abs", "file:/abs", "file://localhost/abs"),
// percent escapes decoded; a plain path is taken as it is.
std::string pathOfUri(const std::string& uri) {
  std::string p = uri;
  if (p.rfind("file:", 0) == 0) {
    p = p.substr(5);
    if (p.rfind("//", 0) == 0) {
      p = p.substr(2);
      p = p.substr(p.find('/') == std::string::npos ? p.size() : p.find('/'));  // drop the host
    }
  }
  std::string out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i] == '%' && i + 2 < p.size() && std::isxdigit(static_cast<unsigned char>(p[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(p[i + 2]))) {
      out += static_cast<char>(std::stoi(p.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += p[i];
    }
  }
  while (out.size() > 1 && out.back() == '/') out.pop_back();
  return out;
}

}  // namespace

FmuInstance::FmuInstance(std::string instanceName, const std::string& guid, const std::string& resourceLocation,
                         const fmi2CallbackFunctions* callbacks, bool loggingOn)
    : name_(std::move(instanceName)), resources_(pathOfUri(resourceLocation)), logging_(loggingOn) {
  if (callbacks) {
    logger_ = callbacks->logger;
    environment_ = callbacks->componentEnvironment;
  }
  const std::string path = resources_ + "/" + kManifestName;
  manifest_ = FmuManifest::fromText(fileBytes(path, "the FMU's manifest (is the resource location right?)"), path);
  if (guid != manifest_.guid)
    throw Error("the GUID '" + guid + "' is not this FMU's ('" + manifest_.guid + "'): modelDescription.xml and binary differ");
  rtol_ = manifest_.rtol;
  for (const FmuVariable& v : manifest_.variables) values_.push_back(v.start);
}

void FmuInstance::log(fmi2Status status, const char* category, const std::string& message) const {
  if (!logger_ || (status == fmi2OK && !logging_)) return;
  std::string escaped;  // the logger takes a printf format
  for (const char c : message) escaped += c == '%' ? std::string("%%") : std::string(1, c);
  logger_(environment_, name_.c_str(), status, category, escaped.c_str());
}

const FmuVariable& FmuInstance::variable(fmi2ValueReference vr) const {
  if (vr >= manifest_.variables.size())
    throw Error("value reference " + std::to_string(vr) + " is not a variable of this FMU (it has " +
                std::to_string(manifest_.variables.size()) + ")");
  return manifest_.variables[vr];
}

void FmuInstance::setupExperiment(bool toleranceDefined, double tolerance, double startTime) {
  if (phase_ != Phase::Instantiated) throw Error("fmi2SetupExperiment is allowed only after fmi2Instantiate");
  if (startTime != 0.0)
    throw Error("the start time must be 0 (the model's time functions start there), got " + exactText(startTime));
  if (toleranceDefined) {
    if (!(tolerance > 0) || !std::isfinite(tolerance)) throw Error("the tolerance must be positive, got " + exactText(tolerance));
    parametersChanged_ = parametersChanged_ || tolerance != rtol_;  // a simulator built for outputs is rebuilt
    rtol_ = tolerance;
  }
}

void FmuInstance::enterInitialization() {
  if (phase_ != Phase::Instantiated) throw Error("fmi2EnterInitializationMode is allowed only once, after instantiation");
  phase_ = Phase::Initialization;
}

void FmuInstance::exitInitialization() {
  if (phase_ != Phase::Initialization) throw Error("fmi2ExitInitializationMode outside initialization mode");
  simulator();
  phase_ = Phase::Stepping;
}

void FmuInstance::terminate() { phase_ = Phase::Terminated; }

void FmuInstance::reset() {
  simulator_.reset();
  model_ = LoadedModel{};
  values_.clear();
  for (const FmuVariable& v : manifest_.variables) values_.push_back(v.start);
  rtol_ = manifest_.rtol;
  parametersChanged_ = false;
  phase_ = Phase::Instantiated;
}

// The model, loaded with the parameters set so far as overrides (again if one changed).
Simulator& FmuInstance::simulator() {
  if (simulator_ && !parametersChanged_) return *simulator_;
  simulator_.reset();
  std::vector<ParameterOverride> overrides = manifest_.overrides;
  for (std::size_t k = 0; k < manifest_.variables.size(); ++k) {
    const FmuVariable& v = manifest_.variables[k];
    if (v.kind != FmuVariable::Kind::Parameter || values_[k] == v.start) continue;
    const auto dot = v.name.find('.');
    overrides.push_back({v.name.substr(0, dot), v.name.substr(dot + 1), exactText(values_[k])});
  }
  model_ = loadModelFile(resources_ + "/" + manifest_.modelFile, overrides);
  SimulatorOptions o;
  o.integrator = manifest_.integrator;
  o.integration.rtol = rtol_;
  o.integration.atol = manifest_.atol;  // 0: the integrator's default, as `odyn run` has it
  if (manifest_.maxStep > 0) o.integration.maxStep = manifest_.maxStep;
  o.integration.fixedStep = manifest_.fixedStep;
  o.start = StartOptions{manifest_.settle, manifest_.initialSpeed};
  // The start (a static equilibrium) is prepared with the inputs the importer has set.
  for (std::size_t k = 0; k < manifest_.variables.size(); ++k)
    if (manifest_.variables[k].kind == FmuVariable::Kind::Input) o.initialInputs[manifest_.variables[k].name] = values_[k];
  simulator_ = std::make_unique<Simulator>(*model_.model, model_.inputs, o);
  channel_.assign(manifest_.variables.size(), -1);
  for (std::size_t k = 0; k < manifest_.variables.size(); ++k) {
    const FmuVariable& v = manifest_.variables[k];
    if (v.kind == FmuVariable::Kind::Output) channel_[k] = simulator_->outputIndex(v.name);
  }
  parametersChanged_ = false;
  return *simulator_;
}

void FmuInstance::getReal(const fmi2ValueReference vr[], std::size_t n, double values[]) {
  for (std::size_t i = 0; i < n; ++i) {
    const FmuVariable& v = variable(vr[i]);
    values[i] = v.kind == FmuVariable::Kind::Output ? simulator().output(channel_[vr[i]]) : values_[vr[i]];
  }
}

void FmuInstance::setReal(const fmi2ValueReference vr[], std::size_t n, const double values[]) {
  for (std::size_t i = 0; i < n; ++i) {
    const FmuVariable& v = variable(vr[i]);
    if (!std::isfinite(values[i])) throw Error("'" + v.name + "': the value must be finite, got " + exactText(values[i]));
    switch (v.kind) {
      case FmuVariable::Kind::Output: throw Error("'" + v.name + "' is an output: it cannot be set");
      case FmuVariable::Kind::Parameter:
        if (phase_ != Phase::Instantiated && phase_ != Phase::Initialization)
          throw Error("parameter '" + v.name + "' is fixed after initialization");
        parametersChanged_ = parametersChanged_ || values[i] != values_[vr[i]];
        break;
      case FmuVariable::Kind::Input:
        // Before the end of initialisation an input is part of the start: rebuilt with it.
        if (phase_ == Phase::Instantiated || phase_ == Phase::Initialization)
          parametersChanged_ = parametersChanged_ || values[i] != values_[vr[i]];
        else if (simulator_)
          simulator_->setInput(v.name, values[i]);
        break;
    }
    values_[vr[i]] = values[i];
  }
}

void FmuInstance::doStep(double t, double h) {
  if (phase_ != Phase::Stepping) throw Error("fmi2DoStep before fmi2ExitInitializationMode or after fmi2Terminate");
  Simulator& sim = simulator();
  if (std::abs(t - sim.time()) > 1e-9 * std::max(1.0, std::abs(t)))
    throw Error("the communication point " + exactText(t) + " s is not the FMU's time " + exactText(sim.time()) + " s");
  sim.doStep(h);
}

Simulator::Snapshot FmuInstance::save() {
  if (phase_ == Phase::Instantiated) throw Error("fmi2GetFMUstate needs initialization mode or later");
  return simulator().save();
}

void FmuInstance::restore(const Simulator::Snapshot& s) {
  if (phase_ == Phase::Instantiated) throw Error("fmi2SetFMUstate needs initialization mode or later");
  for (std::size_t k = 0; k < manifest_.variables.size(); ++k)
    if (manifest_.variables[k].kind == FmuVariable::Kind::Input && !s.inputs.count(manifest_.variables[k].name))
      throw Error("the FMU state has no value for input '" + manifest_.variables[k].name + "': it is of another FMU");
  simulator().restore(s);
  for (std::size_t k = 0; k < manifest_.variables.size(); ++k)
    if (manifest_.variables[k].kind == FmuVariable::Kind::Input) values_[k] = s.inputs.at(manifest_.variables[k].name);
}

namespace {
constexpr char kSnapshotMagic[8] = {'o', 'd', 'y', 'n', 's', 'n', 'a', 'p'};

template <class T>
void putRaw(std::string& out, const T& x) {
  out.append(reinterpret_cast<const char*>(&x), sizeof x);
}

// Reads what putRaw wrote, never past the end.
class ByteReader {
 public:
  ByteReader(const char* p, std::size_t n) : p_(p), n_(n) {}
  template <class T>
  T get() {
    if (sizeof(T) > n_ - at_) throw Error("the serialized FMU state is truncated");
    T x;
    std::memcpy(&x, p_ + at_, sizeof x);
    at_ += sizeof x;
    return x;
  }
  std::size_t count(std::size_t elementBytes) {
    const auto k = get<std::uint64_t>();
    if (k > (n_ - at_) / elementBytes) throw Error("the serialized FMU state is truncated");
    return static_cast<std::size_t>(k);
  }
  std::string text(std::size_t k) {
    std::string s(p_ + at_, k);
    at_ += k;
    return s;
  }
  bool done() const { return at_ == n_; }

 private:
  const char* p_;
  std::size_t n_, at_ = 0;
};

void putVec(std::string& out, const Vec& v) {
  putRaw(out, static_cast<std::uint64_t>(v.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) putRaw(out, v[i]);
}

Vec getVec(ByteReader& r) {
  Vec v(static_cast<Eigen::Index>(r.count(sizeof(double))));
  for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = r.get<double>();
  return v;
}
}  // namespace

// The bytes of a snapshot (this machine's byte order: a state is restored by the FMU that
// saved it, or one built alike).
std::string FmuInstance::serialize(const Simulator::Snapshot& s) {
  std::string out(kSnapshotMagic, sizeof kSnapshotMagic);
  putRaw(out, s.state.t);
  putVec(out, s.state.q);
  putVec(out, s.state.v);
  putVec(out, s.state.z);
  putRaw(out, static_cast<std::uint64_t>(s.state.modes.size()));
  for (const int m : s.state.modes) putRaw(out, static_cast<std::int32_t>(m));
  putRaw(out, static_cast<std::uint64_t>(s.inputs.size()));
  for (const auto& [name, value] : s.inputs) {
    putRaw(out, static_cast<std::uint64_t>(name.size()));
    out += name;
    putRaw(out, value);
  }
  return out;
}

Simulator::Snapshot FmuInstance::deserialize(const char* bytes, std::size_t size) {
  if (size < sizeof kSnapshotMagic || std::memcmp(bytes, kSnapshotMagic, sizeof kSnapshotMagic) != 0)
    throw Error("not a serialized odyn FMU state");
  ByteReader r(bytes + sizeof kSnapshotMagic, size - sizeof kSnapshotMagic);
  Simulator::Snapshot s;
  s.state.t = r.get<double>();
  s.state.q = getVec(r);
  s.state.v = getVec(r);
  s.state.z = getVec(r);
  s.state.modes.resize(r.count(sizeof(std::int32_t)));
  for (int& m : s.state.modes) m = r.get<std::int32_t>();
  const std::size_t inputs = r.count(sizeof(std::uint64_t));
  for (std::size_t k = 0; k < inputs; ++k) {
    const std::string name = r.text(r.count(1));
    s.inputs[name] = r.get<double>();
  }
  if (!r.done()) throw Error("the serialized FMU state has bytes after its end");
  return s;
}

}  // namespace odyn
