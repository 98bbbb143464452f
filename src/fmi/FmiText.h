#pragma once
// Private to the FMI code: the two text helpers the exporter, the manifest and the FMU
// binary share.
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "odyn/core/Error.h"

namespace odyn {

/// x with 17 significant digits: read back, it is the same double.
inline std::string exactText(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

/// The bytes of a file; throws InputError(path, "cannot read <what>") when it cannot be read.
inline std::string fileBytes(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, 0, "cannot read " + what);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace odyn
