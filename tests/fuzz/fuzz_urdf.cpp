// Fuzz target: URDF import through urdfdom into a model.
#include "FuzzSupport.h"
#include "odyn/io/UrdfImport.h"
#include "odyn/system/Model.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string path = odyn::fuzz::inputFile(data, size, ".urdf");
  try {
    odyn::Model m;
    odyn::addUrdf(m, path, odyn::UrdfPlacement{});
    m.finalize();
  } catch (const std::exception&) {
  }
  return 0;
}
