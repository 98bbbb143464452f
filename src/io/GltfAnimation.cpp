#include "odyn/io/GltfAnimation.h"

#include "odyn/io/ResultTable.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "odyn/core/Error.h"
#include "odyn/core/InputFile.h"
#include "odyn/math/Rotation.h"

namespace odyn {

namespace {

using json = nlohmann::json;

std::vector<const Body*> movingBodies(const Model& model) {
  std::vector<const Body*> out;
  for (const auto& b : model.bodies())
    if (!b->isGround()) out.push_back(b.get());
  return out;
}

// ---- Tessellation: triangles in the shape's frame, then placed on the body ----------------

struct Triangles {
  std::vector<float> positions, normals;  // xyz per vertex
  std::vector<std::uint32_t> indices;
  void vertex(const Vec3& p, const Vec3& n) {
    for (int k = 0; k < 3; ++k) positions.push_back(static_cast<float>(p[k]));
    for (int k = 0; k < 3; ++k) normals.push_back(static_cast<float>(n[k]));
  }
  std::uint32_t count() const { return static_cast<std::uint32_t>(positions.size() / 3); }
  // A planar quad a b c d, counter-clockwise seen from its normal's side.
  void quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& n) {
    const std::uint32_t i = count();
    vertex(a, n), vertex(b, n), vertex(c, n), vertex(d, n);
    indices.insert(indices.end(), {i, i + 1, i + 2, i, i + 2, i + 3});
  }
};

void box(const Vec3& size, Triangles& t) {
  const Vec3 h = 0.5 * size;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {-1, 1}) {
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      Vec3 n = Vec3::Zero(), du = Vec3::Zero(), dw = Vec3::Zero();
      n[axis] = sign;
      du[u] = h[u];
      dw[w] = h[w];
      const Vec3 c = n.cwiseProduct(h);
      if (sign > 0) t.quad(c - du - dw, c + du - dw, c + du + dw, c - du + dw, n);
      else t.quad(c - du - dw, c - du + dw, c + du + dw, c + du - dw, n);
    }
}

constexpr int kSegments = 32;

void cylinder(double r, double length, Triangles& t) {
  const double h = 0.5 * length;
  for (int k = 0; k < kSegments; ++k) {  // the side, with radial normals (smooth)
    const double a0 = 2 * M_PI * k / kSegments, a1 = 2 * M_PI * (k + 1) / kSegments;
    const Vec3 n0(std::cos(a0), std::sin(a0), 0), n1(std::cos(a1), std::sin(a1), 0);
    const std::uint32_t i = t.count();
    t.vertex(r * n0 + Vec3(0, 0, -h), n0), t.vertex(r * n1 + Vec3(0, 0, -h), n1);
    t.vertex(r * n1 + Vec3(0, 0, h), n1), t.vertex(r * n0 + Vec3(0, 0, h), n0);
    t.indices.insert(t.indices.end(), {i, i + 1, i + 2, i, i + 2, i + 3});
  }
  for (int sign : {-1, 1}) {  // the caps, as fans
    const Vec3 n(0, 0, sign);
    const std::uint32_t c = t.count();
    t.vertex(Vec3(0, 0, sign * h), n);
    for (int k = 0; k < kSegments; ++k) {
      const double a = 2 * M_PI * k / kSegments;
      t.vertex(Vec3(r * std::cos(a), r * std::sin(a), sign * h), n);
    }
    for (std::uint32_t k = 0; k < kSegments; ++k) {
      const std::uint32_t a = c + 1 + k, b = c + 1 + (k + 1) % kSegments;
      if (sign > 0) t.indices.insert(t.indices.end(), {c, a, b});
      else t.indices.insert(t.indices.end(), {c, b, a});
    }
  }
}

void sphere(double r, Triangles& t) {
  constexpr int rings = 12, sectors = 24;
  const std::uint32_t first = t.count();
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j <= sectors; ++j) {
      const double th = M_PI * i / rings, ph = 2 * M_PI * j / sectors;
      const Vec3 n(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
      t.vertex(r * n, n);
    }
  for (std::uint32_t i = 0; i < rings; ++i)
    for (std::uint32_t j = 0; j < sectors; ++j) {
      const std::uint32_t a = first + i * (sectors + 1) + j, b = a + sectors + 1;
      t.indices.insert(t.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
}

void mesh(const VisualShape& s, Triangles& t) {
  for (const auto& tri : s.triangles) {  // flat: one normal per face
    const Vec3 &a = s.vertices[tri[0]], &b = s.vertices[tri[1]], &c = s.vertices[tri[2]];
    const Vec3 cross = (b - a).cross(c - a);
    const Vec3 n = cross.norm() > 0 ? Vec3(cross.normalized()) : Vec3::UnitZ();
    const std::uint32_t i = t.count();
    t.vertex(a, n), t.vertex(b, n), t.vertex(c, n);
    t.indices.insert(t.indices.end(), {i, i + 1, i + 2});
  }
}

// The shape's triangles in the body frame: placed by its axes and position; a reflection
// reverses the triangles so that they still face outwards.
Triangles tessellate(const VisualShape& s) {
  Triangles t;
  switch (s.type) {
    case VisualShape::Type::Box: box(s.size, t); break;
    case VisualShape::Type::Cylinder: cylinder(s.size.x(), s.size.z(), t); break;
    case VisualShape::Type::Sphere: sphere(s.size.x(), t); break;
    case VisualShape::Type::Mesh: mesh(s, t); break;
  }
  for (std::size_t k = 0; k < t.positions.size(); k += 3) {
    const Vec3 p(t.positions[k], t.positions[k + 1], t.positions[k + 2]);
    const Vec3 n(t.normals[k], t.normals[k + 1], t.normals[k + 2]);
    const Vec3 pb = s.position + s.axes * p, nb = (s.axes * n).normalized();
    for (int i = 0; i < 3; ++i) t.positions[k + i] = static_cast<float>(pb[i]), t.normals[k + i] = static_cast<float>(nb[i]);
  }
  if (s.axes.determinant() < 0)
    for (std::size_t k = 0; k < t.indices.size(); k += 3) std::swap(t.indices[k + 1], t.indices[k + 2]);
  return t;
}

// ---- The binary buffer and its accessors --------------------------------------------------

class GlbBuilder {
 public:
  // Appends data as a buffer view (4-byte aligned) and an accessor; returns the accessor.
  template <class T>
  int accessor(const std::vector<T>& data, int componentType, const char* type, int components, int target,
               json minmax = json()) {
    while (bin_.size() % 4) bin_.push_back(0);
    json view = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", data.size() * sizeof(T)}};
    if (target) view["target"] = target;
    const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
    bin_.insert(bin_.end(), bytes, bytes + data.size() * sizeof(T));
    views_.push_back(view);
    json a = {{"bufferView", views_.size() - 1}, {"componentType", componentType},
              {"count", data.size() / static_cast<std::size_t>(components)}, {"type", type}};
    if (!minmax.is_null()) a["min"] = minmax[0], a["max"] = minmax[1];
    accessors_.push_back(a);
    return static_cast<int>(accessors_.size() - 1);
  }
  json& root() { return root_; }
  void write(const std::string& path) {
    while (bin_.size() % 4) bin_.push_back(0);
    root_["bufferViews"] = views_;
    root_["accessors"] = accessors_;
    root_["buffers"] = json::array({{{"byteLength", bin_.size()}}});
    std::string text = root_.dump(-1, ' ', false, json::error_handler_t::replace);
    while (text.size() % 4) text.push_back(' ');
    std::ofstream out(path, std::ios::binary);
    if (!out) throw OutputError("cannot write the animation file '" + path + "'");
    const auto u32 = [&](std::uint32_t x) { out.write(reinterpret_cast<const char*>(&x), 4); };
    u32(0x46546C67);  // "glTF"
    u32(2);
    u32(static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + bin_.size()));
    u32(static_cast<std::uint32_t>(text.size()));
    u32(0x4E4F534A);  // "JSON"
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    u32(static_cast<std::uint32_t>(bin_.size()));
    u32(0x004E4942);  // "BIN"
    out.write(reinterpret_cast<const char*>(bin_.data()), static_cast<std::streamsize>(bin_.size()));
    if (!out) throw OutputError("writing the animation file '" + path + "' failed");
  }

 private:
  std::vector<unsigned char> bin_;
  json views_ = json::array(), accessors_ = json::array(), root_ = json::object();
};

json minMax(const std::vector<float>& xyz) {
  std::vector<float> lo(3, INFINITY), hi(3, -INFINITY);
  for (std::size_t k = 0; k < xyz.size(); ++k) lo[k % 3] = std::min(lo[k % 3], xyz[k]), hi[k % 3] = std::max(hi[k % 3], xyz[k]);
  return json::array({lo, hi});
}

constexpr int kFloat = 5126, kUint32 = 5125, kArrayBuffer = 34962, kElementArrayBuffer = 34963;

// A mesh of the body's shapes, one primitive and material per shape; -1 when it has none.
int addMesh(GlbBuilder& g, json& meshes, json& materials, const std::string& name, const std::vector<VisualShape>& shapes) {
  if (shapes.empty()) return -1;
  json prims = json::array();
  for (const VisualShape& s : shapes) {
    const Triangles t = tessellate(s);
    const int pos = g.accessor(t.positions, kFloat, "VEC3", 3, kArrayBuffer, minMax(t.positions));
    const int nor = g.accessor(t.normals, kFloat, "VEC3", 3, kArrayBuffer);
    const int idx = g.accessor(t.indices, kUint32, "SCALAR", 1, kElementArrayBuffer);
    materials.push_back({{"pbrMetallicRoughness",
                          {{"baseColorFactor", {s.color.x(), s.color.y(), s.color.z(), 1.0}}, {"metallicFactor", 0.0},
                           {"roughnessFactor", 0.8}}}});
    prims.push_back({{"attributes", {{"POSITION", pos}, {"NORMAL", nor}}}, {"indices", idx}, {"mode", 4},
                     {"material", materials.size() - 1}});
  }
  meshes.push_back({{"name", name}, {"primitives", prims}});
  return static_cast<int>(meshes.size() - 1);
}

// glTF's quaternion (x, y, z, w) of Euler parameters, on the same hemisphere as the
// previous frame's so that interpolation between rows takes the short way.
std::vector<float> rotationTrack(const PoseHistory& h, std::size_t body) {
  std::vector<float> out;
  Quat prev(1, 0, 0, 0);
  for (std::size_t f = 0; f < h.frames(); ++f) {
    Quat e = h.orientations[f][body].normalized();
    if (e.dot(prev) < 0) e = -e;
    prev = e;
    out.insert(out.end(), {static_cast<float>(e[1]), static_cast<float>(e[2]), static_cast<float>(e[3]), static_cast<float>(e[0])});
  }
  return out;
}

void checkHistory(const PoseHistory& h, std::size_t bodies) {
  if (h.frames() == 0) throw Error("no frames to animate (the run wrote no rows)");
  for (std::size_t f = 0; f < h.frames(); ++f) {
    if (!std::isfinite(h.times[f]) || (f > 0 && !(h.times[f] > h.times[f - 1])))
      throw Error("animation frame times must be finite and increasing (frame " + std::to_string(f) + ")");
    if (h.positions[f].size() != bodies || h.orientations[f].size() != bodies) throw Error("animation frame of the wrong size");
    for (std::size_t b = 0; b < bodies; ++b)
      if (!h.positions[f][b].allFinite() || !h.orientations[f][b].allFinite() || !(h.orientations[f][b].norm() > 0))
        throw Error("non-finite body pose in animation frame " + std::to_string(f) + " (t = " + std::to_string(h.times[f]) + ")");
  }
}

}  // namespace

void PoseRecorder::output(const State& s, DynamicSystem&) {
  history_.times.push_back(s.t);
  auto& r = history_.positions.emplace_back();
  auto& p = history_.orientations.emplace_back();
  for (const Body* b : movingBodies(model_)) {
    const int o = b->coordinateOffset();
    r.push_back(s.q.segment<3>(o));
    p.push_back(b->rotates() ? Quat(s.q.segment<4>(o + 3)) : Quat(1, 0, 0, 0));
  }
}

PoseHistory readPoseHistory(const std::string& csvPath, const Model& model) {
  const ResultTable t = readResultCsv(csvPath);
  const auto column = [&](const std::string& name) -> const std::vector<double>& {
    const std::size_t k = t.find(name);
    if (k == ResultTable::npos) throw InputError(csvPath, 1, 0, "no column '" + name + "' (is it the results of this model?)");
    return t.columns[k];
  };
  struct Columns {
    const std::vector<double>* r[3];
    const std::vector<double>* e[4];
    bool rotates;
  };
  std::vector<Columns> cols;
  const std::vector<double>& time = column("time");
  for (const Body* b : movingBodies(model)) {
    Columns c{};
    c.rotates = b->rotates();
    for (int i = 0; i < 3; ++i) c.r[i] = &column(b->name() + "." + "xyz"[i]);
    if (c.rotates)
      for (int i = 0; i < 4; ++i) c.e[i] = &column(b->name() + ".e" + std::to_string(i));
    cols.push_back(c);
  }
  PoseHistory h;
  for (std::size_t row = 0; row < t.rows(); ++row) {
    h.times.push_back(time[row]);
    auto& r = h.positions.emplace_back();
    auto& e = h.orientations.emplace_back();
    for (const Columns& c : cols) {
      r.emplace_back((*c.r[0])[row], (*c.r[1])[row], (*c.r[2])[row]);
      e.push_back(c.rotates ? Quat((*c.e[0])[row], (*c.e[1])[row], (*c.e[2])[row], (*c.e[3])[row]) : Quat(1, 0, 0, 0));
    }
  }
  return h;
}

std::vector<std::vector<VisualShape>> drawnShapes(const Model& model) {
  const std::vector<const Body*> bodies = movingBodies(model);
  std::vector<std::vector<VisualShape>> out(bodies.size());
  std::map<const Body*, std::size_t> slot;
  for (std::size_t k = 0; k < bodies.size(); ++k) slot[bodies[k]] = k, out[k] = bodies[k]->shapes();
  for (const auto& f : model.forces())
    for (const BodyShape& bs : f->visualShapes())
      if (slot.count(bs.body)) out[slot[bs.body]].push_back(bs.shape);
  // The model's extent at its initial pose sizes the default rods.
  Eigen::AlignedBox3d extent;
  for (const Body* b : bodies) {
    const Mat3 A = rotationMatrix(b->properties().orientation.normalized());
    extent.extend(b->properties().position);
    for (const auto& [name, m] : b->markers()) extent.extend(Vec3(b->properties().position + A * m.point));
  }
  const double rod = std::clamp(0.008 * extent.diagonal().norm(), 0.002, 0.03);
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    if (!out[k].empty()) continue;
    VisualShape ball;
    ball.type = VisualShape::Type::Sphere;
    ball.color = Vec3(0.25, 0.45, 0.75);
    for (const auto& [name, m] : bodies[k]->markers()) {
      if (m.point.norm() < 1e-6) continue;
      VisualShape r;
      r.type = VisualShape::Type::Cylinder;
      r.size = Vec3(rod, rod, m.point.norm());
      r.position = 0.5 * m.point;
      r.axes = frameFromZ(m.point);
      r.color = ball.color;
      out[k].push_back(r);
    }
    ball.size = Vec3::Constant((out[k].empty() ? 3.0 : 1.8) * rod);
    out[k].push_back(ball);
  }
  return out;
}

void writeGltfAnimation(const std::string& path, const Model& model, const PoseHistory& h, const std::string& generator) {
  const std::vector<const Body*> bodies = movingBodies(model);
  checkHistory(h, bodies.size());
  const auto shapes = drawnShapes(model);
  GlbBuilder g;
  json nodes = json::array(), meshes = json::array(), materials = json::array(), children = json::array();
  json samplers = json::array(), channels = json::array();
  std::vector<float> times(h.times.begin(), h.times.end());
  const float t0 = times.front();
  for (float& t : times) t -= t0;  // glTF animations start at 0
  const int timeAccessor = g.accessor(times, kFloat, "SCALAR", 1, 0, json::array({{times.front()}, {times.back()}}));
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    json node = {{"name", bodies[b]->name()}};
    const int mesh = addMesh(g, meshes, materials, bodies[b]->name(), shapes[b]);
    if (mesh >= 0) node["mesh"] = mesh;
    std::vector<float> translation;
    for (std::size_t f = 0; f < h.frames(); ++f)
      for (int i = 0; i < 3; ++i) translation.push_back(static_cast<float>(h.positions[f][b][i]));
    std::vector<float> rotation = rotationTrack(h, b);
    node["translation"] = {translation[0], translation[1], translation[2]};
    node["rotation"] = {rotation[0], rotation[1], rotation[2], rotation[3]};
    nodes.push_back(node);
    const int nodeIndex = static_cast<int>(nodes.size() - 1);
    children.push_back(nodeIndex);
    for (const auto& [data, target, type] : {std::tuple{&translation, "translation", "VEC3"}, std::tuple{&rotation, "rotation", "VEC4"}}) {
      const int out = g.accessor(*data, kFloat, type, type[3] - '0', 0);
      samplers.push_back({{"input", timeAccessor}, {"output", out}, {"interpolation", "LINEAR"}});
      channels.push_back({{"sampler", samplers.size() - 1}, {"target", {{"node", nodeIndex}, {"path", target}}}});
    }
  }
  // The model's z up becomes glTF's y up: a quarter turn about x.
  nodes.push_back({{"name", "odyn_world"}, {"rotation", {-std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)}}, {"children", children}});
  json& root = g.root();
  root["asset"] = {{"version", "2.0"}, {"generator", generator}};
  root["scene"] = 0;
  root["scenes"] = json::array({{{"name", "odyn"}, {"nodes", {nodes.size() - 1}}}});
  root["nodes"] = nodes;
  if (!meshes.empty()) root["meshes"] = meshes, root["materials"] = materials;
  root["animations"] = json::array({{{"name", "run"}, {"samplers", samplers}, {"channels", channels}}});
  g.write(path);
}

}  // namespace odyn
