#pragma once
// ResultFile: a results file written row by row while a run goes, in one of the formats
// odyn writes. Rows reach the disk in whole rows, at least every kFlushSeconds, and all of
// them when the file is flushed or closed, so a run that fails keeps every row it wrote.
#include <memory>
#include <string>
#include <vector>

#include "odyn/system/Channels.h"  // Channel

namespace odyn {

/// Longest time rows wait in memory before they are written (s of wall time): a killed
/// run loses at most this much of its results.
inline constexpr double kFlushSeconds = 0.25;

class ResultFile {
 public:
  virtual ~ResultFile() = default;
  /// One row, in the channel order the file was opened with. Throws OutputError.
  virtual void write(const std::vector<double>& values) = 0;
  /// Hands every row written so far to the operating system. Throws OutputError.
  virtual void flush() = 0;
  virtual std::size_t rows() const = 0;
};

enum class ResultFormat { Csv, Hdf5 };

/// "csv" or "hdf5"; throws std::invalid_argument otherwise.
ResultFormat parseResultFormat(const std::string& text);
/// The file extension of a format, with its dot (".csv", ".h5").
std::string resultExtension(ResultFormat format);

/// Creates `path` (replacing it) for `channels`. Throws OutputError when it cannot.
std::unique_ptr<ResultFile> openResultFile(const std::string& path, const std::vector<Channel>& channels,
                                           ResultFormat format, const std::string& modelName = "");

}  // namespace odyn
