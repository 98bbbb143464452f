#include "odyn/core/InputFile.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <system_error>

#include "odyn/core/Error.h"

namespace odyn {

namespace {
thread_local InputFileRecorder* innermostRecorder = nullptr;

// The length of the UTF-8 character starting at text[i], or 0 when the bytes from i are not
// one (RFC 3629, table 3-7 of the Unicode standard: the second byte's range depends on the lead).
std::size_t utf8CharLength(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return k < text.size() ? static_cast<unsigned char>(text[k]) : 0u; };
  const unsigned lead = byte(i);
  if (lead == 0) return 0;
  if (lead < 0x80) return 1;
  unsigned lo = 0x80, hi = 0xBF;
  std::size_t n = 0;
  if (lead >= 0xC2 && lead <= 0xDF) n = 2;
  else if (lead >= 0xE0 && lead <= 0xEF) n = 3, lo = lead == 0xE0 ? 0xA0 : 0x80, hi = lead == 0xED ? 0x9F : 0xBF;
  else if (lead >= 0xF0 && lead <= 0xF4) n = 4, lo = lead == 0xF0 ? 0x90 : 0x80, hi = lead == 0xF4 ? 0x8F : 0xBF;
  else return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  return n;
}

void requireUtf8(const std::string& path, const std::string& what, const std::string& text) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < text.size(); ++column) {
    const std::size_t n = utf8CharLength(text, i);
    if (n == 0) {
      std::ostringstream os;
      os << "the " << what << " is not UTF-8 text: byte 0x" << std::hex << static_cast<unsigned>(static_cast<unsigned char>(text[i]))
         << (text[i] == 0 ? " (NUL)" : "") << " does not begin a valid character; save the file as UTF-8";
      throw InputError(path, line, column, os.str());
    }
    if (text[i] == '\n') ++line, column = 0;
    i += n;
  }
}

}  // namespace

InputFileRecorder::InputFileRecorder() : outer_(innermostRecorder) { innermostRecorder = this; }
InputFileRecorder::~InputFileRecorder() { innermostRecorder = outer_; }

void InputFileRecorder::record(const std::string& path) {
  const std::string p = std::filesystem::absolute(path).lexically_normal().string();
  if (std::find(files_.begin(), files_.end(), p) == files_.end()) files_.push_back(p);
  if (outer_) outer_->record(path);
}

void checkInputFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) throw InputError(path, 0, 0, "cannot open the " + what + ": it does not exist");
  if (!std::filesystem::is_regular_file(st))
    throw InputError(path, 0, 0, "cannot read the " + what + ": not a regular file (a folder, device or pipe)");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(path, 0, 0, "cannot read the " + what + ": " + ec.message());
  if (size > kMaxInputFileBytes)
    throw InputError(path, 0, 0, "the " + what + " is " + std::to_string(size >> 20) + " MiB, more than the " +
                                     std::to_string(kMaxInputFileBytes >> 20) + " MiB odyn reads");
  if (innermostRecorder) innermostRecorder->record(path);
}

std::string readTextFile(const std::string& path, const std::string& what) {
  checkInputFile(path, what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, 0, "cannot open the " + what);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path, 0, 0, "cannot read the " + what);
  requireUtf8(path, what, text);
  return text;
}

}  // namespace odyn
