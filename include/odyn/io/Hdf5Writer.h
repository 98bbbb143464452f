#pragma once
// HDF5 time histories (docs/results.md, "HDF5"): one 1-D dataset of doubles per channel at
// the file's root, chunked, shuffled and deflated, with attributes `unit` and `name` (the
// channel's name as written in the CSV; a '/' in it becomes "%2F" in the dataset's name).
// Rows are buffered and appended whenever a chunk fills and at least every 2 s (a partial
// chunk appended is rewritten whole, and SWMR does not reuse its old space); the file is written in
// HDF5's single-writer/multiple-reader mode, so it can be read while the run goes and stays
// readable, up to the last flush, when the run is killed.
#include <memory>
#include <string>
#include <vector>

#include "odyn/io/ResultFile.h"

namespace odyn {

class Hdf5Writer final : public ResultFile {
 public:
  /// Creates path with a dataset per channel. Throws OutputError on failure.
  Hdf5Writer(const std::string& path, const std::vector<Channel>& channels, const std::string& modelName);
  ~Hdf5Writer() override;
  void write(const std::vector<double>& values) override;
  void flush() override;
  std::size_t rows() const override;

  /// The dataset name of a channel ('/' escaped, as HDF5 takes it for a group separator).
  static std::string datasetName(const std::string& channel);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace odyn
