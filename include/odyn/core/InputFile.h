#pragma once
// Every input file odyn reads (model files, parts, URDF, TIR) is checked first: it must be
// a regular file of bounded size, so `/dev/zero`, a folder or a pipe is an error naming the
// file, never an unbounded read.
#include <cstdint>
#include <string>

namespace odyn {

/// Largest input file read (bytes).
inline constexpr std::uintmax_t kMaxInputFileBytes = 64u << 20;

/// Throws InputError(path, 0, 0, "<what>: ...") unless path is a regular file of at most
/// kMaxInputFileBytes.
void checkInputFile(const std::string& path, const std::string& what);

}  // namespace odyn
