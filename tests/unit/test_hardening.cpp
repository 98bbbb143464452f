// Hardening (issue 18): inputs that used to crash, hang or be accepted silently.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "odyn/core/Error.h"
#include "odyn/core/InputFile.h"
#include "odyn/io/UrdfImport.h"
#include "odyn/io/ModelFile.h"
#include "odyn/math/Tables.h"
#include "odyn/system/Model.h"

using namespace odyn;

// A NaN or infinite argument reached `locate` and read past the table (heap-buffer-overflow
// under ASan, a segfault in release). Now NaN gives NaN (which the element's non-finite
// check then names) and infinities clamp to the ends.
TEST(Tables, NonFiniteArgumentsNeverReadPastTheTable) {
  const LinearTable t({0.0, 1.0, 2.0}, {10.0, 20.0, 40.0});
  EXPECT_TRUE(std::isnan(t(std::nan(""))));
  EXPECT_EQ(t(INFINITY), 40.0);
  EXPECT_EQ(t(-INFINITY), 10.0);
  EXPECT_EQ(t(1e300), 40.0);
  const Table2D m({0.0, 1.0}, {0.0, 1.0, 2.0}, {{0.0, 1.0, 2.0}, {3.0, 4.0, 5.0}});
  EXPECT_TRUE(std::isnan(m(std::nan(""), 0.5)));
  EXPECT_TRUE(std::isnan(m(0.5, std::nan(""))));
  EXPECT_EQ(m(INFINITY, INFINITY), 5.0);
  EXPECT_EQ(m(-1e300, -INFINITY), 0.0);
}

// Include chains of thousands of levels overflowed the stack in the composer's recursion.
// Nesting is bounded (64 levels) with an error naming where the chain started.
TEST(ModelFileLimits, DeepIncludeChainIsAnErrorNotAStackOverflow) {
  const auto dir = std::filesystem::temp_directory_path() / "odyn_deep_include";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const int depth = 2000;
  for (int k = 0; k < depth; ++k) {
    std::string name = "p";  // appended, not "p" + ...: GCC 12's false -Wrestrict
    name += std::to_string(k);
    name += ".yaml";
    std::ofstream f(dir / name);
    if (k + 1 < depth) f << "include:\n  - {file: p" << k + 1 << ".yaml, prefix: x_}\n";
    else f << "bodies:\n  - {name: b, mass: 1, inertia: [1, 1, 1]}\n";
  }
  try {
    loadModelFile((dir / "p0.yaml").string());
    FAIL() << "a 2000-level include chain was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nested more than 64 levels deep (from p0.yaml)"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

// Reading a device or a folder as a model file never hangs or reads without bound.
TEST(ModelFileLimits, DevicesAndFoldersAreNotReadAsModelFiles) {
  for (const char* path : {"/dev/zero", "/tmp"}) {
    try {
      loadModelFile(path);
      FAIL() << path << " was read";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
    }
  }
}

// A URDF chain of 8000 links overflowed the stack in the recursive tree walk. The walk is
// iterative now: the chain loads, every link a body and every joint a revolute.
TEST(UrdfLimits, LongChainLoadsWithoutStackOverflow) {
  const auto dir = std::filesystem::temp_directory_path() / "odyn_long_urdf";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const int links = 8000;
  {
    std::ofstream u(dir / "chain.urdf");
    u << "<?xml version=\"1.0\"?>\n<robot name=\"chain\">\n  <link name=\"base\"/>\n";
    for (int k = 1; k <= links; ++k)
      u << "  <link name=\"l" << k << "\"><inertial><origin xyz=\"0 0 0.05\"/><mass value=\"0.1\"/>"
        << "<inertia ixx=\"1e-4\" ixy=\"0\" ixz=\"0\" iyy=\"1e-4\" iyz=\"0\" izz=\"1e-5\"/></inertial></link>\n";
    for (int k = 1; k <= links; ++k) {
      u << "  <joint name=\"j" << k << "\" type=\"continuous\"><parent link=\"";
      if (k == 1) u << "base";
      else u << "l" << k - 1;
      u << "\"/><child link=\"l" << k << "\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"0 1 0\"/></joint>\n";
    }
    u << "</robot>\n";
    std::ofstream m(dir / "chain.yaml");
    m << "odyn: 1\nurdf:\n  - {file: chain.urdf}\n";
  }
  const LoadedModel lm = loadModelFile((dir / "chain.yaml").string());
  EXPECT_EQ(lm.model->numBodies(), links);
  EXPECT_EQ(lm.model->numEquations(), 5 * links);
  EXPECT_NE(lm.model->findBody("l8000"), nullptr);
  std::filesystem::remove_all(dir);
}

// TinyXML 2.6 (under urdfdom) steps a multi-byte character's whole length even past the end
// of the text: a URDF ending in 0xE5 0xE5 made it read beyond its buffer (tests/fuzz/fuzz_urdf).
// Every text urdfdom parses is checked as UTF-8 first; the error names the byte's line and column.
namespace {

std::string writeBytes(const std::string& name, const std::string& bytes) {
  const std::string path = ::testing::TempDir() + "odyn_hardening_" + name + "_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name();
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

void expectNotUtf8(const std::string& bytes, int line, int column, const std::string& byteText) {
  const std::string path = writeBytes("bad_utf8.txt", bytes);
  try {
    readTextFile(path, "URDF file");
    ADD_FAILURE() << "accepted: " << byteText;
  } catch (const InputError& e) {
    const std::string where = ":" + std::to_string(line) + ":" + std::to_string(column) + ":";
    EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what() << " (expected " << where << ")";
    EXPECT_NE(std::string(e.what()).find("byte " + byteText), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(TextFiles, ValidUtf8IsReadWhole) {
  // ASCII, 2-, 3- and 4-byte characters (é, €, U+FFFD, U+10FFFF) and a byte order mark.
  const std::string text = "\xEF\xBB\xBFlink \xC3\xA9\n\xE2\x82\xAC \xEF\xBF\xBD \xF4\x8F\xBF\xBF end\n";
  EXPECT_EQ(readTextFile(writeBytes("good_utf8.txt", text), "text"), text);
}

TEST(TextFiles, InvalidUtf8NamesTheLineAndColumnOfTheFirstBadByte) {
  expectNotUtf8("<robot>\n  \xE5\xE5", 2, 3, "0xe5");             // truncated at the end of the file
  expectNotUtf8("ab\xC3(", 1, 3, "0xc3");                          // a lead byte without its continuation
  expectNotUtf8("\xC0\x80", 1, 1, "0xc0");                         // overlong NUL
  expectNotUtf8("\xE0\x80\xAF", 1, 1, "0xe0");                     // overlong '/'
  expectNotUtf8("x\n\xC3\xA9\xED\xA0\x80", 2, 2, "0xed");          // a surrogate, after a 2-byte character
  expectNotUtf8("\xF4\x90\x80\x80", 1, 1, "0xf4");                 // beyond U+10FFFF
  expectNotUtf8("\x80", 1, 1, "0x80");                             // a stray continuation byte
  expectNotUtf8(std::string("a\0b", 3), 1, 2, "0x0 (NUL)");         // XML allows no NUL
}

TEST(UrdfLimits, UrdfEndingInsideAMultiByteCharacterIsAnInputError) {
  const std::string path = writeBytes("truncated.urdf", "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n  <link name=\"a\"/>\n  \xE5\xE5");
  Model m;
  try {
    addUrdf(m, path, UrdfPlacement{});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":4:3:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not UTF-8"), std::string::npos) << e.what();
  }
}

// urdfdom 3.0 prints some texts of the file as a printf format: "0%n" in an origin wrote
// through a null pointer (tests/fuzz/fuzz_urdf). A '%' anywhere, comments included (an
// attribute value "<!--" would hide one from a comment-skipping scan), and the character
// references TinyXML decodes to '%' are input errors naming the line and column.
TEST(UrdfLimits, PercentSignIsAnInputErrorInEveryForm) {
  const std::string head = "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n";
  const std::string link =
      "  <link name=\"a\"><inertial><origin xyz=\"0 0 0\"/><mass value=\"1\"/>"
      "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>\n</robot>\n";
  Model ok;
  addUrdf(ok, writeBytes("no_percent.urdf", head + "  <!-- steel &#38; &#x26; -->\n" + link), UrdfPlacement{});
  EXPECT_EQ(ok.numBodies(), 1);
  const std::pair<std::string, std::string> cases[] = {
      {"  <!-- a -->\n  <link name=\"b\"><inertial><origin xyz=\"0 0 0%n\"/>", ":4:46:"},
      {"  <link name=\"b\"><inertial><origin xyz=\"0 0 0&#37;n\"/>", ":3:46:"},
      {"  <link name=\"b\"><inertial><origin xyz=\"0 0 0&#x25;n\"/>", ":3:46:"},
      {"  <link name=\"b\"><inertial><origin xyz=\"0 0 0&#X0025;n\"/>", ":3:46:"},
      {"  <a b=\"<!--\"/><origin xyz=\"0 0 0%n\"/><!-- -->", ":3:34:"},
      {"  <!-- 100% -->\n", ":3:11:"}};
  int k = 0;
  for (const auto& [body, where] : cases) {
    Model m;
    try {
      addUrdf(m, writeBytes("percent_" + std::to_string(k++) + ".urdf", head + body + link), UrdfPlacement{});
      ADD_FAILURE() << "accepted: " << body;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what() << " (expected " << where << ")";
      EXPECT_NE(std::string(e.what()).find("'%'"), std::string::npos) << e.what();
    }
  }
}
