// Fuzz target: the TIR (Magic Formula tire property) file reader.
#include "FuzzSupport.h"
#include "odyn/vehicle/TirFile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string path = odyn::fuzz::inputFile(data, size, ".tir");
  try {
    odyn::readTirFile(path);
  } catch (const std::exception&) {
  }
  return 0;
}
