#pragma once
// ZipWriter: writes a ZIP archive of stored (uncompressed) entries, the container an FMU is
// (FMI 2.0, section 2.3). Written from the format's public description (PKWARE APPNOTE.TXT,
// sections 4.3-4.4: local headers, central directory, end record; CRC-32 with the
// reflected polynomial 0xEDB88320). Stored entries keep the writer small and the FMU's
// binary loadable straight from an unpacked copy; archives stay below 4 GiB (no ZIP64).
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace odyn {

class ZipWriter {
 public:
  /// Throws OutputError when the file cannot be created.
  explicit ZipWriter(const std::string& path);
  /// Adds an entry (name with '/' separators, relative, no ".." component; UTF-8).
  void add(const std::string& name, const std::string& bytes);
  /// Writes the central directory; throws OutputError on a write failure or an archive
  /// past the 4 GiB the format without ZIP64 can address.
  void finish();

  /// CRC-32 of the ZIP format (exposed for its test).
  static std::uint32_t crc32(const std::string& bytes);

 private:
  struct Entry {
    std::string name;
    std::uint32_t crc = 0, size = 0, offset = 0;
    std::uint32_t flags = 0;
  };
  std::string path_;
  std::ofstream out_;
  std::vector<Entry> entries_;
  std::uint64_t offset_ = 0;
  bool finished_ = false;
  void put(const std::string& bytes);
};

}  // namespace odyn
