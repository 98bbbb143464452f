// Fuzz target: the YAML model reader (parts resolved relative to the temporary file, so an
// input can include the seed corpus's neighbours only by absolute path). Any exception is a
// reported error; a crash, a leak, undefined behaviour or a hang is a finding.
#include "FuzzSupport.h"
#include "odyn/io/ModelFile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string path = odyn::fuzz::inputFile(data, size, ".yaml");
  try {
    odyn::loadModelFile(path);
  } catch (const std::exception&) {
  }
  return 0;
}
