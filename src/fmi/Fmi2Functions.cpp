// The fmi2 C functions of an odyn FMU (co-simulation): each is a thin, exception-proof
// shell around FmuInstance. No exception crosses into the importer: a failure is logged
// (category logStatusError) and returned as fmi2Error.
#include <memory>

#include "FmuInstance.h"
#include "odyn/fmi/Fmi2Api.h"

using odyn::FmuInstance;

namespace {

constexpr const char* kErrorCategory = "logStatusError";

// Runs f on the instance; a throw becomes fmi2Error with the message logged.
template <class F>
fmi2Status guarded(fmi2Component c, const char* function, F&& f) {
  auto* self = static_cast<FmuInstance*>(c);
  if (!self) return fmi2Error;
  try {
    f(*self);
    return fmi2OK;
  } catch (const std::exception& e) {
    self->log(fmi2Error, kErrorCategory, std::string(function) + ": " + e.what());
  } catch (...) {
    self->log(fmi2Error, kErrorCategory, std::string(function) + ": unknown failure");
  }
  return fmi2Error;
}

// Integer, Boolean and String variables: this FMU has none, so only an empty request succeeds.
fmi2Status noneOfThisType(fmi2Component c, const char* function, size_t nvr) {
  return guarded(c, function, [&](FmuInstance&) {
    if (nvr > 0) throw std::runtime_error("this FMU has Real variables only");
  });
}

fmi2Status unsupported(fmi2Component c, const char* function, const char* what) {
  return guarded(c, function, [&](FmuInstance&) { throw std::runtime_error(what); });
}

using Snapshot = odyn::Simulator::Snapshot;

}  // namespace

extern "C" {

const char* fmi2GetTypesPlatform(void) { return "default"; }
const char* fmi2GetVersion(void) { return "2.0"; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t, const fmi2String[]) {
  return guarded(c, "fmi2SetDebugLogging", [&](FmuInstance& self) { self.setLogging(loggingOn == fmi2True); });
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID, fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions* functions, fmi2Boolean, fmi2Boolean loggingOn) {
  const std::string name = instanceName ? instanceName : "";
  auto report = [&](const std::string& message) {
    if (functions && functions->logger)
      functions->logger(functions->componentEnvironment, name.c_str(), fmi2Error, kErrorCategory, "%s", message.c_str());
  };
  if (fmuType != fmi2CoSimulation) {
    report("fmi2Instantiate: this FMU supports co-simulation only");
    return nullptr;
  }
  try {
    return new FmuInstance(name, fmuGUID ? fmuGUID : "", fmuResourceLocation ? fmuResourceLocation : "", functions,
                           loggingOn == fmi2True);
  } catch (const std::exception& e) {
    report(std::string("fmi2Instantiate: ") + e.what());
  } catch (...) {
    report("fmi2Instantiate: unknown failure");
  }
  return nullptr;
}

void fmi2FreeInstance(fmi2Component c) { delete static_cast<FmuInstance*>(c); }

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance, fmi2Real startTime,
                               fmi2Boolean, fmi2Real) {
  return guarded(c, "fmi2SetupExperiment",
                 [&](FmuInstance& self) { self.setupExperiment(toleranceDefined == fmi2True, tolerance, startTime); });
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  return guarded(c, "fmi2EnterInitializationMode", [](FmuInstance& self) { self.enterInitialization(); });
}
fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  return guarded(c, "fmi2ExitInitializationMode", [](FmuInstance& self) { self.exitInitialization(); });
}
fmi2Status fmi2Terminate(fmi2Component c) {
  return guarded(c, "fmi2Terminate", [](FmuInstance& self) { self.terminate(); });
}
fmi2Status fmi2Reset(fmi2Component c) {
  return guarded(c, "fmi2Reset", [](FmuInstance& self) { self.reset(); });
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
  return guarded(c, "fmi2GetReal", [&](FmuInstance& self) { self.getReal(vr, nvr, value); });
}
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
  return guarded(c, "fmi2SetReal", [&](FmuInstance& self) { self.setReal(vr, nvr, value); });
}
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference[], size_t nvr, fmi2Integer[]) {
  return noneOfThisType(c, "fmi2GetInteger", nvr);
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference[], size_t nvr, fmi2Boolean[]) {
  return noneOfThisType(c, "fmi2GetBoolean", nvr);
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference[], size_t nvr, fmi2String[]) {
  return noneOfThisType(c, "fmi2GetString", nvr);
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference[], size_t nvr, const fmi2Integer[]) {
  return noneOfThisType(c, "fmi2SetInteger", nvr);
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference[], size_t nvr, const fmi2Boolean[]) {
  return noneOfThisType(c, "fmi2SetBoolean", nvr);
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference[], size_t nvr, const fmi2String[]) {
  return noneOfThisType(c, "fmi2SetString", nvr);
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* state) {
  return guarded(c, "fmi2GetFMUstate", [&](FmuInstance& self) {
    auto snapshot = std::make_unique<Snapshot>(self.save());
    if (*state) *static_cast<Snapshot*>(*state) = std::move(*snapshot);  // overwrite the given state
    else *state = snapshot.release();
  });
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) {
  return guarded(c, "fmi2SetFMUstate", [&](FmuInstance& self) {
    if (!state) throw std::runtime_error("no state given");
    self.restore(*static_cast<Snapshot*>(state));
  });
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* state) {
  return guarded(c, "fmi2FreeFMUstate", [&](FmuInstance&) {
    if (!state) return;
    delete static_cast<Snapshot*>(*state);
    *state = nullptr;
  });
}
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t* size) {
  return guarded(c, "fmi2SerializedFMUstateSize", [&](FmuInstance&) {
    if (!state) throw std::runtime_error("no state given");
    *size = FmuInstance::serialize(*static_cast<Snapshot*>(state)).size();
  });
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte bytes[], size_t size) {
  return guarded(c, "fmi2SerializeFMUstate", [&](FmuInstance&) {
    if (!state) throw std::runtime_error("no state given");
    const std::string s = FmuInstance::serialize(*static_cast<Snapshot*>(state));
    if (s.size() > size) throw std::runtime_error("the buffer is smaller than fmi2SerializedFMUstateSize says");
    std::copy(s.begin(), s.end(), bytes);
  });
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size, fmi2FMUstate* state) {
  return guarded(c, "fmi2DeSerializeFMUstate", [&](FmuInstance&) {
    auto snapshot = std::make_unique<Snapshot>(FmuInstance::deserialize(bytes, size));
    if (*state) *static_cast<Snapshot*>(*state) = std::move(*snapshot);
    else *state = snapshot.release();
  });
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2ValueReference[],
                                        size_t, const fmi2Real[], fmi2Real[]) {
  return unsupported(c, "fmi2GetDirectionalDerivative", "directional derivatives are not provided");
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2Integer[],
                                       const fmi2Real[]) {
  return unsupported(c, "fmi2SetRealInputDerivatives", "inputs are held over a step (canInterpolateInputs=false)");
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2Integer[], fmi2Real[]) {
  return unsupported(c, "fmi2GetRealOutputDerivatives", "output derivatives are not provided (maxOutputDerivativeOrder=0)");
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize, fmi2Boolean) {
  return guarded(c, "fmi2DoStep", [&](FmuInstance& self) { self.doStep(currentCommunicationPoint, communicationStepSize); });
}
fmi2Status fmi2CancelStep(fmi2Component c) {
  return unsupported(c, "fmi2CancelStep", "steps run synchronously: there is none to cancel");
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind, fmi2Status*) {
  return unsupported(c, "fmi2GetStatus", "steps run synchronously: no status to ask for");
}
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real* value) {
  return guarded(c, "fmi2GetRealStatus", [&](FmuInstance& self) {
    if (s != fmi2LastSuccessfulTime) throw std::runtime_error("only fmi2LastSuccessfulTime is a Real status");
    *value = self.time();
  });
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind, fmi2Integer*) {
  return unsupported(c, "fmi2GetIntegerStatus", "there is no Integer status");
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean* value) {
  return guarded(c, "fmi2GetBooleanStatus", [&](FmuInstance&) {
    if (s != fmi2Terminated) throw std::runtime_error("only fmi2Terminated is a Boolean status");
    *value = fmi2False;
  });
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind, fmi2String*) {
  return unsupported(c, "fmi2GetStringStatus", "there is no String status");
}

}  // extern "C"
