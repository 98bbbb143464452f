#include "odyn/io/CsvWriter.h"

#include <cstdio>

#include "odyn/core/Error.h"

namespace odyn {

CsvWriter::CsvWriter(const std::string& path, const std::vector<Channel>& channels)
    : out_(path), path_(path), columns_(channels.size()) {
  if (!out_) throw Error("cannot open '" + path + "' for writing");
  for (std::size_t k = 0; k < channels.size(); ++k) {
    if (k) out_ << ',';
    out_ << channels[k].name << " [" << channels[k].unit << "]";
  }
  out_ << '\n';
  out_.flush();
}

void CsvWriter::write(const std::vector<double>& values) {
  if (values.size() != columns_)
    throw Error("CSV row for '" + path_ + "' has " + std::to_string(values.size()) +
                " values, expected " + std::to_string(columns_));
  char buf[32];
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k) out_ << ',';
    std::snprintf(buf, sizeof buf, "%.17g", values[k]);
    out_ << buf;
  }
  out_ << '\n';
  out_.flush();
  ++rows_;
  if (!out_) throw Error("write to '" + path_ + "' failed");
}

}  // namespace odyn
