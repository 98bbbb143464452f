#include "odyn/core/InputFile.h"

#include <filesystem>
#include <algorithm>
#include <system_error>

#include "odyn/core/Error.h"

namespace odyn {

namespace {
thread_local InputFileRecorder* innermostRecorder = nullptr;
}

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

}  // namespace odyn
