#pragma once
// libFuzzer harness support: the readers take paths, so each input is written to a file of
// this process's own (the fuzzer may run several jobs side by side).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace odyn::fuzz {

inline std::string inputFile(const uint8_t* data, std::size_t size, const char* extension) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("odyn_fuzz_" + std::to_string(::getpid()) + extension)).string();
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace odyn::fuzz
