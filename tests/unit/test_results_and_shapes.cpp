// Results people can use (issue 17): channel selection by globs, HDF5 dataset names, body
// shapes from the model file (boxes, links between markers, OBJ meshes, mirrored parts), the
// wheel a tire draws, and the glTF animation's buffer holding exactly the recorded poses.
// (The file's structure is checked by the Khronos validator in tests/visual.)
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

#include "odyn/core/Error.h"
#include "odyn/integrators/Scenario.h"
#include "odyn/system/DynamicSystem.h"
#include "odyn/io/ChannelSelection.h"
#include "odyn/io/GltfAnimation.h"
#include "odyn/io/Hdf5Writer.h"
#include "odyn/io/ModelFile.h"
#include "odyn/io/ObjMesh.h"
#include "odyn/models/ReferenceModels.h"

using namespace odyn;

namespace {

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "odyn_shapes_" + name;
  std::ofstream(path) << text;
  return path;
}

const std::vector<Channel> kChannels = {{"time", "s"}, {"arm.x", "m"}, {"arm.y", "m"}, {"tire_fl.Fz", "N"},
                                        {"tire_fr.Fz", "N"}, {"rocker.angle", "rad"}};

}  // namespace

TEST(ChannelSelection, GlobsKeepModelOrderWithTimeFirst) {
  EXPECT_EQ(selectChannels(kChannels, {"tire_f?.Fz", "arm.[x]"}), (std::vector<std::size_t>{0, 1, 3, 4}));
  EXPECT_EQ(selectChannels(kChannels, {"*"}).size(), kChannels.size());
  EXPECT_EQ(selectChannels(kChannels, {"time"}), (std::vector<std::size_t>{0}));
  EXPECT_EQ(selectChannels(kChannels, {"*.angle", "*.angle"}), (std::vector<std::size_t>{0, 5}));
}

TEST(ChannelSelection, APatternMatchingNothingIsAnErrorNamingIt) {
  try {
    selectChannels(kChannels, {"arm.x", "tyre_*"});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'tyre_*' matches no channel"), std::string::npos) << e.what();
  }
}

TEST(Hdf5Writer, DatasetNamesEscapeTheGroupSeparator) {
  EXPECT_EQ(Hdf5Writer::datasetName("arm.x"), "arm.x");
  EXPECT_EQ(Hdf5Writer::datasetName("a/b%c"), "a%2Fb%25c");
  EXPECT_EQ(Hdf5Writer::datasetName("."), "%2E");
}

TEST(ObjMesh, PolygonsBecomeFansAndBadIndicesNameTheLine) {
  const std::string good = writeFile("quad.obj", "# a quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1 -1//1\n");
  const ObjMesh m = readObjMesh(good);
  ASSERT_EQ(m.vertices.size(), 4u);
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.triangles[1], (std::array<int, 3>{0, 2, 3}));
  const std::string bad = writeFile("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
  try {
    readObjMesh(bad);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":3:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos) << e.what();
  }
}

TEST(BodyShapes, ReadFromTheModelFileMirroredWithTheirPart) {
  writeFile("tet.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  const std::string part = writeFile("part.yaml", R"(bodies:
  - name: arm
    mass: 1
    inertia: [0.1, 0.1, 0.1]
    position: [0, 0.5, 0]
    markers:
      - {name: inner, point_global: [0, 0.2, 0]}
      - {name: outer, point_global: [0, 0.9, 0.1]}
    shapes:
      - {type: box, size: [0.1, 0.2, 0.3], point: [0, 0.1, 0], color: [1, 0, 0]}
      - {type: link, from: inner, to: outer, radius: 0.01}
      - {type: mesh, file: odyn_shapes_tet.obj, scale: 2}
)");
  const std::string model = writeFile("model.yaml", R"(include:
  - {file: odyn_shapes_part.yaml, prefix: l_}
  - {file: odyn_shapes_part.yaml, prefix: r_, mirror_y: true}
)");
  const LoadedModel lm = loadModelFile(model);
  for (const char* side : {"l_arm", "r_arm"}) {
    const Body* b = lm.model->findBody(side);
    ASSERT_NE(b, nullptr);
    const double sy = side[0] == 'l' ? 1.0 : -1.0;
    ASSERT_EQ(b->shapes().size(), 3u) << side;
    const VisualShape& box = b->shapes()[0];
    EXPECT_EQ(box.type, VisualShape::Type::Box);
    EXPECT_TRUE(box.size.isApprox(Vec3(0.1, 0.2, 0.3)));
    EXPECT_TRUE(box.position.isApprox(Vec3(0, 0.1 * sy, 0)));
    EXPECT_TRUE(box.color.isApprox(Vec3(1, 0, 0)));
    const VisualShape& link = b->shapes()[1];  // from inner (body y = -0.3) to outer (0.4, z 0.1)
    EXPECT_EQ(link.type, VisualShape::Type::Cylinder);
    EXPECT_NEAR(link.size.z(), std::hypot(0.7, 0.1), 1e-12);
    EXPECT_TRUE(link.position.isApprox(Vec3(0, 0.05 * sy, 0.05)));
    EXPECT_TRUE(link.axes.col(2).isApprox(Vec3(0, 0.7 * sy, 0.1).normalized()));
    const VisualShape& mesh = b->shapes()[2];
    ASSERT_EQ(mesh.vertices.size(), 4u);
    EXPECT_TRUE(mesh.vertices[3].isApprox(Vec3(0, 0, 2)));
    EXPECT_NEAR(mesh.axes.determinant(), sy, 1e-12);  // the mirrored part's mesh is reflected
  }
}

TEST(BodyShapes, ATireDrawsItsWheelWithTheTirFilesWidth) {
  const std::string model = writeFile("tire.yaml", std::string(R"(bodies:
  - name: wheel
    mass: 10
    inertia: [0.5, 0.8, 0.5]
    position: [0, 0, 0.3]
    markers:
      - {name: hub, z_axis: [0, 1, 0], x_axis: [1, 0, 0]}
joints:
  - {name: axle, type: revolute, i: wheel.hub, j: ground.hub}
ground:
  markers:
    - {name: hub, point: [0, 0, 0.3], z_axis: [0, 1, 0], x_axis: [1, 0, 0]}
forces:
  - {name: tire, type: tire, hub: wheel.hub, tir: )") + ODYN_SOURCE_DIR + "/models/tires/pacejka2006_205_60R15.tir, free_radius: 0.33}\n");
  const LoadedModel lm = loadModelFile(model);
  const auto shapes = drawnShapes(*lm.model);
  ASSERT_EQ(shapes.size(), 1u);
  ASSERT_EQ(shapes[0].size(), 1u);  // the wheel: no default drawing besides it
  const VisualShape& w = shapes[0][0];
  EXPECT_EQ(w.type, VisualShape::Type::Cylinder);
  EXPECT_DOUBLE_EQ(w.size.x(), 0.33);
  EXPECT_DOUBLE_EQ(w.size.z(), 0.205);  // WIDTH of the TIR file
  EXPECT_TRUE(w.axes.col(2).isApprox(Vec3::UnitY()));
}

namespace {

// The GLB's JSON and binary chunks.
struct Glb {
  nlohmann::json json;
  std::string bin;
};

Glb readGlb(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  const std::string all((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  std::uint32_t head[5];
  std::memcpy(head, all.data(), sizeof head);
  EXPECT_EQ(head[0], 0x46546C67u);
  EXPECT_EQ(head[1], 2u);
  EXPECT_EQ(head[2], all.size());
  Glb g;
  g.json = nlohmann::json::parse(all.substr(20, head[3]));
  g.bin = all.substr(20 + head[3] + 8);
  return g;
}

std::vector<float> accessorFloats(const Glb& g, int accessor) {
  const auto& a = g.json["accessors"][accessor];
  const auto& v = g.json["bufferViews"][a["bufferView"].get<int>()];
  std::vector<float> out(v["byteLength"].get<std::size_t>() / 4);
  std::memcpy(out.data(), g.bin.data() + v["byteOffset"].get<std::size_t>(), out.size() * 4);
  return out;
}

}  // namespace

TEST(GltfAnimation, TheBufferHoldsTheRecordedPosesAndTimes) {
  auto model = models::andrewsMechanism();
  PoseRecorder poses(*model);
  IntegratorOptions o;
  o.rtol = o.atol = 1e-8;
  DynamicSystem sys(*model, LinearAlgebra::Sparse);
  State s = model->initialState();
  const RunResult r = makeIntegrator("pece", o)->run(sys, s, 0.01, 0.001, &poses, {});
  ASSERT_TRUE(r.completed) << r.message;
  const std::string path = testing::TempDir() + "odyn_andrews.glb";
  writeGltfAnimation(path, *model, poses.history(), "odyn test");
  const Glb g = readGlb(path);
  const PoseHistory& h = poses.history();
  ASSERT_EQ(g.json["animations"].size(), 1u);
  const auto& anim = g.json["animations"][0];
  const std::vector<float> times = accessorFloats(g, anim["samplers"][0]["input"].get<int>());
  ASSERT_EQ(times.size(), h.frames());
  for (std::size_t f = 0; f < h.frames(); ++f) EXPECT_FLOAT_EQ(times[f], static_cast<float>(h.times[f] - h.times[0]));
  int checked = 0;
  for (const auto& ch : anim["channels"]) {
    const int node = ch["target"]["node"].get<int>(), body = node;  // body nodes come first, in model order
    const std::vector<float> out = accessorFloats(g, anim["samplers"][ch["sampler"].get<int>()]["output"].get<int>());
    for (std::size_t f = 0; f < h.frames(); ++f) {
      if (ch["target"]["path"] == "translation") {
        for (int i = 0; i < 3; ++i) ASSERT_FLOAT_EQ(out[3 * f + i], static_cast<float>(h.positions[f][body][i]));
      } else {  // the same rotation, up to the sign a quaternion may take
        const Quat e = h.orientations[f][body].normalized();
        const Quat q(out[4 * f + 3], out[4 * f], out[4 * f + 1], out[4 * f + 2]);
        ASSERT_NEAR(std::abs(q.dot(e)), 1.0, 1e-6);
      }
    }
    ++checked;
  }
  EXPECT_EQ(checked, 2 * model->numBodies());
  EXPECT_EQ(g.json["nodes"].back()["name"], "odyn_world");
}

TEST(GltfAnimation, NonFiniteOrEmptyHistoriesAreRefused) {
  auto model = models::andrewsMechanism();
  PoseHistory h;
  EXPECT_THROW(writeGltfAnimation(testing::TempDir() + "odyn_empty.glb", *model, h, "t"), Error);
  h.times = {0.0};
  h.positions = {std::vector<Vec3>(model->numBodies(), Vec3::Zero())};
  h.orientations = {std::vector<Quat>(model->numBodies(), Quat(1, 0, 0, 0))};
  h.positions[0][2].x() = NAN;
  EXPECT_THROW(writeGltfAnimation(testing::TempDir() + "odyn_nan.glb", *model, h, "t"), Error);
}
