#pragma once
// Model files written by unit tests. CTest runs each test (and each parameter of a TEST_P)
// as its own process, two at a time: a file name shared by two instances is a race (one
// truncates the file while the other reads it), so each name carries the running test's.
#include <gtest/gtest.h>

#include <cctype>
#include <fstream>
#include <string>

namespace odyn::test {

/// TempDir()/odyn_<prefix>_<name>__<suite>_<test>.yaml holding text; its path.
inline std::string writeTestModel(const std::string& prefix, const std::string& name, const std::string& text) {
  std::string tag;
  if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info())
    tag = std::string("__") + info->test_suite_name() + "_" + info->name();
  for (char& c : tag)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') c = '_';
  const std::string path = ::testing::TempDir() + "odyn_" + prefix + "_" + name + tag + ".yaml";
  std::ofstream(path) << text;
  return path;
}

}  // namespace odyn::test
