// Fuzz target: load a model and integrate it briefly with PECE (bounded in steps and wall
// time), so that what the readers accept is also exercised by the solver.
#include "FuzzSupport.h"
#include "odyn/integrators/PeceIntegrator.h"
#include "odyn/io/ModelFile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string path = odyn::fuzz::inputFile(data, size, ".yaml");
  try {
    odyn::LoadedModel lm = odyn::loadModelFile(path);
    odyn::DynamicSystem sys(*lm.model, odyn::LinearAlgebra::Sparse);
    odyn::State s = lm.model->initialState();
    odyn::IntegratorOptions o;
    o.rtol = o.atol = 1e-6;
    o.maxSteps = 2000;
    o.maxWallSeconds = 1.0;
    odyn::PeceIntegrator pece(o);
    pece.run(sys, s, 0.05, 0.01, nullptr, {});
  } catch (const std::exception&) {
  }
  return 0;
}
