#include "odyn/io/CsvWriter.h"

#include <charconv>
#include <cstdio>

#include "odyn/core/Error.h"

namespace odyn {

namespace {
// RFC 4180: a field with a comma, quote or line break is quoted, its quotes doubled.
std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}
}  // namespace

CsvWriter::CsvWriter(const std::string& path, const std::vector<Channel>& channels)
    : out_(path), path_(path), columns_(channels.size()) {
  if (!out_) throw OutputError("cannot open '" + path + "' for writing");
  std::string header;
  for (std::size_t k = 0; k < channels.size(); ++k) {
    if (k) header += ',';
    header += csvField(channels[k].name + " [" + channels[k].unit + "]");
  }
  header += '\n';
  out_.write(header.data(), static_cast<std::streamsize>(header.size()));
  out_.flush();
  if (!out_) throw OutputError("write to '" + path_ + "' failed (disk full or not writable)");
}

void CsvWriter::write(const std::vector<double>& values) {
  if (values.size() != columns_)
    throw Error("CSV row for '" + path_ + "' has " + std::to_string(values.size()) +
                " values, expected " + std::to_string(columns_));
  // The whole row is formatted first and handed over in one write: a run killed mid-way
  // leaves complete rows (at most a last partial one from the operating system's buffer).
  row_.clear();
  // The shortest text that reads back as the same double (std::to_chars): exact, and never
  // longer than %.17g (issue 17; a result of the car is 3 % smaller, most values need 17 digits).
  char buf[32];
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k) row_ += ',';
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, values[k]);
    row_.append(buf, ec == std::errc() ? end : buf);
  }
  row_ += '\n';
  out_.write(row_.data(), static_cast<std::streamsize>(row_.size()));
  out_.flush();
  if (!out_) throw OutputError("write to '" + path_ + "' failed (disk full or not writable)");
  ++rows_;
}

}  // namespace odyn
