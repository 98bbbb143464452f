// The override sweep (issue 18): every numeric parameter of the shipped CVT powertrain and
// car models set to NaN, infinity, -1, 0 and 1e300. Each case must end as bad input (an
// odyn::InputError or ModelError naming the element or key), as a run that completes with
// finite results, or as a run that stops with a message: never a crash, never raw library
// text, never "completed" with a non-finite value in the results.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "odyn/core/Error.h"
#include "odyn/integrators/PeceIntegrator.h"
#include "odyn/io/ModelFile.h"

using namespace odyn;

namespace {

struct Collector final : OutputSink {
  bool finite = true;
  void output(const State& s, DynamicSystem&) override {
    finite = finite && s.q.allFinite() && s.v.allFinite() && s.z.allFinite();
  }
};

struct Tally {
  int badInput = 0, completed = 0, stopped = 0;
};

// One case; returns "" when its outcome is acceptable, else what was wrong.
std::string runCase(const std::string& path, const ModelParameter& p, const std::string& value, double tEnd, Tally& tally) {
  const std::string label = p.element + "." + p.key + "=" + value;
  if (std::getenv("ODYN_SWEEP_VERBOSE")) std::fprintf(stderr, "case %s\n", label.c_str());
  LoadedModel lm;
  try {
    lm = loadModelFile(path, {ParameterOverride{p.element, p.key, value}});
  } catch (const InputError& e) {
    ++tally.badInput;
    const std::string m = e.what();
    if (m.find(p.element) == std::string::npos && m.find(p.key) == std::string::npos)
      return label + ": the error names neither the element nor the key: " + m;
    return "";
  }
  try {
    DynamicSystem sys(*lm.model, LinearAlgebra::Sparse);
    State s = lm.model->initialState();
    IntegratorOptions o;
    o.rtol = o.atol = 1e-6;
    o.maxWallSeconds = 20;
    PeceIntegrator pece(o);
    Collector c;
    const RunResult r = pece.run(sys, s, tEnd, tEnd / 4, &c, {});
    if (r.completed) {
      ++tally.completed;
      if (!c.finite) return label + ": completed with non-finite results";
    } else {
      ++tally.stopped;
      if (r.message.empty()) return label + ": stopped without a message";
    }
  } catch (const Error& e) {  // odyn's own, with its message
    ++tally.stopped;
  } catch (const std::exception& e) {
    return label + ": raw exception reached the user: " + e.what();
  }
  return "";
}

void sweep(const std::string& file, double tEnd, std::size_t minimumCases) {
  const std::string path = std::string(ODYN_SOURCE_DIR) + "/models/" + file;
  const std::vector<ModelParameter> params = listParameters(path);
  Tally tally;
  std::size_t cases = 0;
  for (const ModelParameter& p : params) {
    if (p.element == "simulation") continue;  // run settings: the sweep sets its own
    for (const char* v : {".nan", ".inf", "-1", "0", "1e300"}) {
      ++cases;
      // A list gets the bad value in its first component.
      std::string value = v;
      if (!p.value.empty() && p.value.front() == '[') {
        const auto comma = p.value.find(',');
        value = "[" + value + (comma == std::string::npos ? "]" : p.value.substr(comma));
      }
      const std::string problem = runCase(path, p, value, tEnd, tally);
      EXPECT_EQ(problem, "");
    }
  }
  std::printf("%s: %zu parameters, %zu cases: %d bad input, %d completed, %d stopped with a message\n", file.c_str(),
              params.size(), cases, tally.badInput, tally.completed, tally.stopped);
  EXPECT_GE(cases, minimumCases);
}

}  // namespace

TEST(OverrideSweep, CvtPowertrain) { sweep("cvt_powertrain.yaml", 0.5, 100); }

TEST(OverrideSweep, Vehicle14Car) { sweep("vehicle14.yaml", 0.02, 250); }
TEST(OverrideSweep, Vehicle14CoupledWithTheCvt) { sweep("vehicle14_cvt.yaml", 0.02, 250); }
