#pragma once
// CSV time histories written row by row and flushed, so a run that stops keeps its rows.
#include <fstream>
#include <string>
#include <vector>

#include "odyn/system/Channels.h"  // Channel

namespace odyn {

class CsvWriter {
 public:
  /// Opens path and writes the header "name [unit],...". Throws odyn::Error on failure.
  CsvWriter(const std::string& path, const std::vector<Channel>& channels);
  /// Writes one row; values.size() must equal the channel count.
  void write(const std::vector<double>& values);
  std::size_t rows() const { return rows_; }

 private:
  std::ofstream out_;
  std::string path_;
  std::size_t columns_ = 0;
  std::size_t rows_ = 0;
  std::string row_;  // formatting buffer, reused
};

}  // namespace odyn
