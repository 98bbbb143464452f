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
    : path_(path), columns_(channels.size()), lastFlush_(std::chrono::steady_clock::now()) {
  // Unbuffered: each flush is one write of whole rows, never a row split by a full buffer.
  out_.rdbuf()->pubsetbuf(nullptr, 0);
  out_.open(path, std::ios::binary | std::ios::trunc);
  if (!out_) throw OutputError("cannot open '" + path + "' for writing");
  for (std::size_t k = 0; k < channels.size(); ++k) {
    if (k) pending_ += ',';
    pending_ += csvField(channels[k].name + " [" + channels[k].unit + "]");
  }
  pending_ += '\n';
  flush();
}

CsvWriter::~CsvWriter() {
  try {
    flush();
  } catch (const OutputError&) {
    // Reported by the writes that failed before; a destructor cannot report it again.
  }
}

void CsvWriter::write(const std::vector<double>& values) {
  if (values.size() != columns_)
    throw Error("CSV row for '" + path_ + "' has " + std::to_string(values.size()) +
                " values, expected " + std::to_string(columns_));
  // The shortest text that reads back as the same double (std::to_chars): exact, and never
  // longer than %.17g.
  char buf[32];
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k) pending_ += ',';
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, values[k]);
    pending_.append(buf, ec == std::errc() ? end : buf);
  }
  pending_ += '\n';
  ++rows_;
  const auto now = std::chrono::steady_clock::now();
  if (pending_.size() > (1u << 20) || std::chrono::duration<double>(now - lastFlush_).count() >= kFlushSeconds) flush();
}

void CsvWriter::flush() {
  lastFlush_ = std::chrono::steady_clock::now();
  if (pending_.empty()) return;
  out_.write(pending_.data(), static_cast<std::streamsize>(pending_.size()));
  out_.flush();
  pending_.clear();
  if (!out_) throw OutputError("write to '" + path_ + "' failed (disk full or not writable)");
}

}  // namespace odyn
