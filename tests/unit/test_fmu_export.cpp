// FMU export (issue 13), the parts below the importer's checks (tests/fmu/fmpy_check.py):
// the ZIP container against the format's published check value and layout, the manifest
// read back exactly, the exported variables of a small model, the input signal reader's
// errors, and the stepping API's outputs before its first step.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "odyn/core/Error.h"
#include "odyn/fmi/FmuExport.h"
#include "odyn/fmi/ZipWriter.h"
#include "odyn/integrators/Simulator.h"
#include "odyn/io/InputSignal.h"

using namespace odyn;

namespace {

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::uint32_t le32At(const std::string& b, std::size_t at) {
  std::uint32_t x = 0;
  for (int k = 3; k >= 0; --k) x = (x << 8) | static_cast<unsigned char>(b[at + static_cast<std::size_t>(k)]);
  return x;
}

std::string written(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

template <class F>
std::string message(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

// A box pushed by an input force, its mass a parameter; its tire-free part in another file.
std::string boxModel() {
  const std::string dir = testing::TempDir() + "odyn_fmu_box/";
  std::filesystem::create_directories(dir + "parts");
  std::ofstream(dir + "parts/rail.yaml") << "odyn: 1\nname: rail\nbodies:\n"
                                            "  - {name: cart, mass: 1.0, inertia: [1, 1, 1], position: [0, 1, 0]}\n";
  std::ofstream(dir + "box.yaml") << "odyn: 1\nname: pushed box\ngravity: [0, 0, 0]\n"
                                     "include: [{file: parts/rail.yaml, prefix: r_}]\n"
                                     "bodies:\n  - {name: box, mass: 2.0, inertia: [1, 1, 1], position: [0, 0, 0],\n"
                                     "     markers: [{name: c, point: [0, 0, 0]}]}\n"
                                     "forces:\n  - {name: push, type: point_force, marker: box.c, direction: [1, 0, 0],\n"
                                     "     magnitude: {input: {name: force, initial: 2.0}}}\n";
  return dir + "box.yaml";
}

}  // namespace

// The check value of the ZIP format's CRC-32 (APPNOTE 4.4.7; "123456789" -> CBF43926).
TEST(ZipWriter, Crc32HasThePublishedCheckValue) {
  EXPECT_EQ(ZipWriter::crc32("123456789"), 0xCBF43926u);
  EXPECT_EQ(ZipWriter::crc32(""), 0u);
}

// Local headers, then the central directory the end record points to, entry by entry.
TEST(ZipWriter, WritesStoredEntriesAndADirectoryThatPointsAtThem) {
  const std::string path = testing::TempDir() + "odyn_test.zip";
  {
    ZipWriter z(path);
    z.add("a.txt", "hello");
    z.add("dir/b.bin", std::string("\0\1\2", 3));
    z.finish();
  }
  const std::string b = fileBytes(path);
  ASSERT_GE(b.size(), 22u);
  EXPECT_EQ(le32At(b, 0), 0x04034b50u);
  EXPECT_EQ(b.substr(30, 5), "a.txt");
  EXPECT_EQ(b.substr(35, 5), "hello");
  EXPECT_EQ(le32At(b, 14), ZipWriter::crc32("hello"));
  const std::size_t end = b.size() - 22;
  EXPECT_EQ(le32At(b, end), 0x06054b50u);
  EXPECT_EQ(static_cast<unsigned char>(b[end + 10]), 2u);  // entries
  const std::uint32_t dir = le32At(b, end + 16);
  EXPECT_EQ(le32At(b, dir), 0x02014b50u);
  EXPECT_EQ(le32At(b, end + 12), end - dir);  // directory size
  EXPECT_EQ(message([&] { ZipWriter(path).add("../escape", "x"); }), "ZipWriter: bad entry name '../escape'");
}

TEST(FmuManifest, ReadsBackWhatItWritesExactly) {
  FmuManifest m;
  m.guid = "{1}";
  m.modelName = "a model";
  m.modelIdentifier = "a_model";
  m.modelFile = "dir/model.yaml";
  m.overrides = {ParameterOverride::parse("driver.pedal={input: {name: pedal, initial: 1}}")};
  m.rtol = 1.0 / 3.0;
  m.settle = true;
  m.initialSpeed = 0.1;
  m.variables = {{FmuVariable::Kind::Input, "pedal", "", 0.7}, {FmuVariable::Kind::Output, "clutch.torque", "N m", 0},
                 {FmuVariable::Kind::Parameter, "engine.inertia", "", 0.0984}};
  const FmuManifest r = FmuManifest::fromText(m.toText(), "m");
  EXPECT_EQ(r.toText(), m.toText());
  EXPECT_EQ(r.rtol, 1.0 / 3.0);
  EXPECT_EQ(r.overrides.at(0).value, "{input: {name: pedal, initial: 1}}");
  EXPECT_EQ(r.variables.at(1).unit, "N m");
  EXPECT_EQ(r.variables.at(2).start, 0.0984);
  EXPECT_TRUE(r.settle);
  EXPECT_EQ(message([] { FmuManifest::fromText("odyn-fmu-manifest 1\nmodel_file x\nrtol abc\n", "m"); }),
            "m:3:1: not a number: 'abc'");
  EXPECT_EQ(message([] { FmuManifest::fromText("something else\n", "m"); }),
            "m:1:1: not an odyn FMU manifest (first line 'something else')");
}

// The variables of the box: its input, its channels (not time) with units, its parameters;
// the included part travels with the model; the GUID follows the content.
TEST(FmuExport, ExportsInputsOutputsParametersAndTheFilesTheModelReads) {
  const std::string model = boxModel(), fmu = testing::TempDir() + "odyn_box.fmu";
  FmuExportOptions o;
  o.binary = ODYN_FMU_BINARY;
  const FmuExportReport r = exportFmu(model, fmu, o);
  const FmuManifest& m = r.manifest;
  EXPECT_EQ(m.modelIdentifier, "pushed_box");
  EXPECT_EQ(m.modelFile, "box.yaml");
  EXPECT_EQ(r.resources, (std::vector<std::string>{"box.yaml", "parts/rail.yaml"}));
  auto find = [&](const std::string& name) {
    for (const FmuVariable& v : m.variables)
      if (v.name == name) return &v;
    return static_cast<const FmuVariable*>(nullptr);
  };
  ASSERT_NE(find("force"), nullptr);
  EXPECT_EQ(find("force")->kind, FmuVariable::Kind::Input);
  EXPECT_EQ(find("force")->start, 2.0);
  ASSERT_NE(find("box.x"), nullptr);
  EXPECT_EQ(find("box.x")->unit, "m");
  ASSERT_NE(find("box.mass"), nullptr);
  EXPECT_EQ(find("box.mass")->kind, FmuVariable::Kind::Parameter);
  EXPECT_EQ(find("box.mass")->start, 2.0);
  EXPECT_EQ(find("time"), nullptr);
  const std::string xml = modelDescriptionXml(m, m.modelName);
  EXPECT_NE(xml.find("<ScalarVariable name=\"force\" valueReference=\"0\" causality=\"input\""), std::string::npos);
  EXPECT_NE(xml.find("modelIdentifier=\"pushed_box\""), std::string::npos);
  EXPECT_NE(xml.find("<Unit name=\"m\"/>"), std::string::npos);
  const std::string bytes = fileBytes(fmu);
  EXPECT_NE(bytes.find("resources/parts/rail.yaml"), std::string::npos);
  EXPECT_NE(bytes.find("binaries/linux64/pushed_box.so"), std::string::npos);
  o.overrides = {ParameterOverride::parse("box.mass=3")};
  const FmuExportReport heavier = exportFmu(model, fmu, o);
  EXPECT_NE(heavier.manifest.guid, m.guid);
  o.binary = "/nonexistent/odyn_fmu2.so";
  EXPECT_NE(message([&] { exportFmu(model, fmu, o); }).find("the FMU binary '/nonexistent/odyn_fmu2.so' does not exist"),
            std::string::npos);
}

TEST(InputSignal, ReadsHeldRowsAndNamesTheLineOfABadOne) {
  const InputSignal s = InputSignal::readCsv(written("sig_ok.csv", "# pedal\ntime [s],pedal [-],brake\n0,1,0\n2.5,0.3,1\n"));
  EXPECT_EQ(s.names, (std::vector<std::string>{"pedal", "brake"}));
  EXPECT_EQ(s.times, (std::vector<double>{0, 2.5}));
  EXPECT_EQ(s.rows.at(1), (std::vector<double>{0.3, 1}));
  const std::string a = written("sig_a.csv", "time,pedal\n0,1\n1,x\n");
  EXPECT_EQ(message([&] { InputSignal::readCsv(a); }), a + ":3:2: 'x' is not a finite number");
  const std::string b = written("sig_b.csv", "time,pedal\n0,1\n1,0\n1,2\n");
  EXPECT_EQ(message([&] { InputSignal::readCsv(b); }),
            b + ":4:1: times must increase (this row's time is not after the last one's)");
  const std::string c = written("sig_c.csv", "t,pedal\n0,1\n");
  EXPECT_EQ(message([&] { InputSignal::readCsv(c); }), c + ":1:1: the header must be 'time,<input>,...'");
  const std::string d = written("sig_d.csv", "time,pedal\n0.5,1\n");
  EXPECT_EQ(message([&] { InputSignal::readCsv(d); }), d + ":2:1: the first row must be at time 0");
  const std::string e = written("sig_e.csv", "time,pedal\n0,1,2\n");
  EXPECT_EQ(message([&] { InputSignal::readCsv(e); }), e + ":2:1: the row has 3 fields, the header 2");
}

// An importer reads the outputs at t = 0, before any step (FMI's initial unknowns): the
// coupled car's redundant rows must be chosen by then, as an integrator chooses them.
TEST(SimulatorOutputs, AreReadableBeforeTheFirstStep) {
  const std::string file = std::string(ODYN_SOURCE_DIR) + "/models/vehicle14_cvt.yaml";
  LoadedModel lm = loadModelFile(file, {ParameterOverride::parse("driver.pedal={input: {name: pedal, initial: 1}}")});
  Simulator sim(*lm.model, lm.inputs);
  for (std::size_t k = 0; k < sim.outputs().size(); ++k)
    ASSERT_TRUE(std::isfinite(sim.output(static_cast<int>(k)))) << sim.outputs()[k].name;
  EXPECT_EQ(sim.output("vehicle.speed"), 0.0);
}
