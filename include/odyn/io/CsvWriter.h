#pragma once
// CSV time histories: a header "name [unit],...", then one row per output at the shortest
// precision that reads back the same double. Rows are collected and written whole, at
// least every kFlushSeconds, so a killed run leaves no torn row and loses little.
#include <chrono>
#include <fstream>
#include <string>
#include <vector>

#include "odyn/io/ResultFile.h"

namespace odyn {

class CsvWriter final : public ResultFile {
 public:
  /// Opens path and writes the header. Throws OutputError on failure.
  CsvWriter(const std::string& path, const std::vector<Channel>& channels);
  ~CsvWriter() override;
  /// Writes one row; values.size() must equal the channel count.
  void write(const std::vector<double>& values) override;
  void flush() override;
  std::size_t rows() const override { return rows_; }

 private:
  std::ofstream out_;
  std::string path_;
  std::size_t columns_ = 0;
  std::size_t rows_ = 0;
  std::string pending_;  // whole rows not yet written
  std::chrono::steady_clock::time_point lastFlush_;
};

}  // namespace odyn
