#include "odyn/fmi/ZipWriter.h"

#include <array>

#include "odyn/core/Error.h"

namespace odyn {

namespace {

void le16(std::string& s, std::uint32_t x) {
  s += static_cast<char>(x & 0xff);
  s += static_cast<char>((x >> 8) & 0xff);
}
void le32(std::string& s, std::uint32_t x) {
  le16(s, x & 0xffff);
  le16(s, x >> 16);
}

// 1980-01-01 00:00 in MS-DOS date/time: entries carry a fixed stamp so the same inputs give
// the same archive, byte for byte.
constexpr std::uint32_t kDosTime = 0, kDosDate = (0u << 9) | (1u << 5) | 1u;
constexpr std::uint64_t kZip32Limit = 0xffffffffu;

// Bit 11: the name is UTF-8 (APPNOTE 4.4.4), set for any byte past ASCII, so that readers
// (Python's zipfile among them) do not take it for code page 437.
std::uint32_t flagsOf(const std::string& name) {
  for (const char c : name)
    if (static_cast<unsigned char>(c) >= 0x80) return 1u << 11;
  return 0;
}

}  // namespace

std::uint32_t ZipWriter::crc32(const std::string& bytes) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xffffffffu;
  for (const char ch : bytes) c = table[(c ^ static_cast<unsigned char>(ch)) & 0xff] ^ (c >> 8);
  return c ^ 0xffffffffu;
}

ZipWriter::ZipWriter(const std::string& path) : path_(path), out_(path, std::ios::binary | std::ios::trunc) {
  if (!out_) throw OutputError("cannot create '" + path + "'");
}

void ZipWriter::put(const std::string& bytes) {
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out_) throw OutputError("writing '" + path_ + "' failed");
  offset_ += bytes.size();
  if (offset_ > kZip32Limit) throw OutputError("'" + path_ + "' would pass the 4 GiB a ZIP archive without ZIP64 holds");
}

void ZipWriter::add(const std::string& name, const std::string& bytes) {
  if (finished_) throw Error("ZipWriter: add after finish");
  const std::string padded = "/" + name + "/";
  if (name.empty() || name.front() == '/' || padded.find("/../") != std::string::npos || name.size() > 0xffff)
    throw Error("ZipWriter: bad entry name '" + name + "'");
  if (bytes.size() > kZip32Limit) throw OutputError("'" + name + "' is larger than a ZIP entry without ZIP64 holds");
  Entry e{name, crc32(bytes), static_cast<std::uint32_t>(bytes.size()), static_cast<std::uint32_t>(offset_), flagsOf(name)};
  std::string h;
  le32(h, 0x04034b50u);  // local file header
  le16(h, 20);           // version needed: 2.0
  le16(h, e.flags);      // general purpose flags
  le16(h, 0);            // method: stored
  le16(h, kDosTime);
  le16(h, kDosDate);
  le32(h, e.crc);
  le32(h, e.size);  // compressed size = size (stored)
  le32(h, e.size);
  le16(h, static_cast<std::uint32_t>(name.size()));
  le16(h, 0);  // extra field length
  h += name;
  put(h);
  put(bytes);
  entries_.push_back(std::move(e));
}

void ZipWriter::finish() {
  if (finished_) return;
  finished_ = true;
  const std::uint64_t dirStart = offset_;
  std::string d;
  for (const Entry& e : entries_) {
    le32(d, 0x02014b50u);  // central directory header
    le16(d, (3u << 8) | 20u);  // made by: Unix, 2.0
    le16(d, 20);
    le16(d, e.flags);
    le16(d, 0);  // method: stored
    le16(d, kDosTime);
    le16(d, kDosDate);
    le32(d, e.crc);
    le32(d, e.size);
    le32(d, e.size);
    le16(d, static_cast<std::uint32_t>(e.name.size()));
    le16(d, 0);  // extra
    le16(d, 0);  // comment
    le16(d, 0);  // disk number
    le16(d, 0);  // internal attributes
    le32(d, 0644u << 16);  // external attributes: Unix mode rw-r--r--
    le32(d, e.offset);
    d += e.name;
  }
  put(d);
  if (entries_.size() > 0xffff) throw OutputError("'" + path_ + "': more than 65535 entries need ZIP64");
  std::string end;
  le32(end, 0x06054b50u);  // end of central directory
  le16(end, 0);
  le16(end, 0);
  le16(end, static_cast<std::uint32_t>(entries_.size()));
  le16(end, static_cast<std::uint32_t>(entries_.size()));
  le32(end, static_cast<std::uint32_t>(d.size()));
  le32(end, static_cast<std::uint32_t>(dirStart));
  le16(end, 0);  // comment length
  put(end);
  out_.close();
  if (!out_) throw OutputError("closing '" + path_ + "' failed");
}

}  // namespace odyn
