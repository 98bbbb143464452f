#pragma once
// Every input file odyn reads (model files, parts, URDF, TIR) is checked first: it must be
// a regular file of bounded size, so `/dev/zero`, a folder or a pipe is an error naming the
// file, never an unbounded read.
#include <cstdint>
#include <string>
#include <vector>

namespace odyn {

/// Largest input file read (bytes).
inline constexpr std::uintmax_t kMaxInputFileBytes = 64u << 20;

/// Throws InputError(path, 0, 0, "<what>: ...") unless path is a regular file of at most
/// kMaxInputFileBytes.
void checkInputFile(const std::string& path, const std::string& what);

/// The whole file as text, after checkInputFile: it must be UTF-8 (RFC 3629: no overlong
/// forms, surrogates or truncated sequences) without NUL bytes, or InputError names the line
/// and column of the first bad byte. Readers built on TinyXML (urdfdom) need this: TinyXML
/// 2.6 steps a multi-byte character's full length even past the end of the text (a file
/// ending in 0xE5 0xE5 made it read beyond its buffer; found by tests/fuzz/fuzz_urdf).
std::string readTextFile(const std::string& path, const std::string& what);

/// While one lives, every file checkInputFile accepts on this thread is recorded in it (and
/// in the recorders around it), in the order read: the FMU exporter packs a model file's
/// parts, URDF and TIR files this way, whatever element read them.
class InputFileRecorder {
 public:
  InputFileRecorder();
  ~InputFileRecorder();
  InputFileRecorder(const InputFileRecorder&) = delete;
  InputFileRecorder& operator=(const InputFileRecorder&) = delete;
  /// Absolute, normalized paths, each once.
  const std::vector<std::string>& files() const { return files_; }

 private:
  friend void checkInputFile(const std::string&, const std::string&);
  void record(const std::string& path);
  std::vector<std::string> files_;
  InputFileRecorder* outer_;
};

}  // namespace odyn
