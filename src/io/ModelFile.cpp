// YAML model files -> Model. One reader for every element kind; each element's keys are
// checked (unknown keys get a suggestion), values are type-checked, and every error names
// the file, line, column and element.
#include "odyn/io/ModelFile.h"
#include "odyn/io/UrdfImport.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "odyn/core/Error.h"
#include "odyn/core/InputFile.h"
#include "odyn/math/Rotation.h"
#include "odyn/math/Tables.h"
#include "odyn/multibody/constraints/Drivers.h"
#include "odyn/multibody/constraints/Joints.h"
#include "odyn/multibody/forces/Bushing.h"
#include "odyn/multibody/forces/Gravity.h"
#include "odyn/multibody/forces/PointLoads.h"
#include "odyn/multibody/forces/RotationalSpringDamper.h"
#include "odyn/multibody/forces/SpringDamper.h"
#include "odyn/powertrain/Clutch.h"
#include "odyn/powertrain/Cvt.h"
#include "odyn/powertrain/Driver.h"
#include "odyn/powertrain/Engine.h"
#include "odyn/powertrain/LumpedVehicle.h"
#include "odyn/powertrain/WheelDrive.h"
#include "odyn/powertrain/WorkMeter.h"
#include "odyn/vehicle/AeroDrag.h"
#include "odyn/vehicle/Brake.h"
#include "odyn/vehicle/TirFile.h"
#include "odyn/vehicle/VehicleSensor.h"
#include "odyn/vehicle/Tire.h"

namespace odyn {

ParameterOverride ParameterOverride::parse(const std::string& text) {
  const auto eq = text.find('='), dot = text.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 || dot + 1 == eq)
    throw std::invalid_argument("override '" + text + "' is not of the form element.key=value");
  return {text.substr(0, dot), text.substr(dot + 1, eq - dot - 1), text.substr(eq + 1)};
}

namespace {

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> d(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t prev = d[0]++;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cur = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, prev + (a[i - 1] == b[j - 1] ? 0 : 1)});
      prev = cur;
    }
  }
  return d[b.size()];
}

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const {
    const YAML::Mark m = at.Mark();
    throw InputError(file_, m.line + 1, m.column + 1, what);
  }
  [[noreturn]] void fail(const YAML::Mark& m, const std::string& what) const {
    throw InputError(file_, m.line + 1, m.column + 1, what);
  }

  // An element's map: unknown keys are errors, with the nearest known key suggested.
  void checkKeys(const YAML::Node& n, const std::string& who, const std::vector<std::string>& known) const {
    if (!n.IsMap()) fail(n, who + ": expected a map of keys");
    std::set<std::string> seen;
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      // YAML keeps the first of two equal keys and drops the second without a word.
      if (!seen.insert(k).second) fail(kv.first, who + ": duplicate key '" + k + "'");
      if (std::find(known.begin(), known.end(), k) != known.end()) continue;
      // Nearest by edit distance; ties go to the longer common prefix ("bodys" -> "bodies").
      std::string best;
      std::size_t bestD = 1000, bestPrefix = 0;
      for (const auto& c : known) {
        const std::size_t d = editDistance(k, c);
        std::size_t prefix = 0;
        while (prefix < k.size() && prefix < c.size() && k[prefix] == c[prefix]) ++prefix;
        if (d < bestD || (d == bestD && prefix > bestPrefix)) {
          bestD = d;
          bestPrefix = prefix;
          best = c;
        }
      }
      fail(kv.first, who + ": unknown key '" + k + "'" + (bestD <= 3 ? "; did you mean '" + best + "'?" : ""));
    }
  }

  double number(const YAML::Node& n, const std::string& key, const std::string& who, std::optional<double> def = {}) const {
    const YAML::Node v = n[key];
    if (!v) {
      if (def) return *def;
      fail(n, who + ": missing required key '" + key + "'");
    }
    if (!v.IsScalar()) fail(v, who + ": '" + key + "' must be a number");
    double x = 0;
    try {
      x = v.as<double>();
    } catch (const YAML::Exception&) {
      fail(v, who + ": '" + key + "' must be a number, got '" + v.Scalar() + "'");
    }
    if (!std::isfinite(x)) fail(v, who + ": '" + key + "' must be a finite number, got '" + v.Scalar() + "'");
    return x;
  }
  int integer(const YAML::Node& n, const std::string& key, const std::string& who, int def) const {
    const YAML::Node v = n[key];
    if (!v) return def;
    try {
      return v.as<int>();
    } catch (const YAML::Exception&) {
      fail(v, who + ": '" + key + "' must be an integer");
    }
  }
  bool boolean(const YAML::Node& n, const std::string& key, const std::string& who, bool def) const {
    const YAML::Node v = n[key];
    if (!v) return def;
    try {
      return v.as<bool>();
    } catch (const YAML::Exception&) {
      fail(v, who + ": '" + key + "' must be true or false");
    }
  }
  std::string text(const YAML::Node& n, const std::string& key, const std::string& who, std::optional<std::string> def = {}) const {
    const YAML::Node v = n[key];
    if (!v) {
      if (def) return *def;
      fail(n, who + ": missing required key '" + key + "'");
    }
    if (!v.IsScalar()) fail(v, who + ": '" + key + "' must be a string");
    return v.Scalar();
  }
  std::vector<double> numbers(const YAML::Node& v, const std::string& what) const {
    if (!v.IsSequence()) fail(v, what + " must be a list of numbers");
    std::vector<double> out;
    for (const auto& e : v) {
      try {
        out.push_back(e.as<double>());
      } catch (const YAML::Exception&) {
        fail(e, what + " must be a list of numbers");
      }
      if (!std::isfinite(out.back())) fail(e, what + " must be finite numbers, got '" + e.Scalar() + "'");
    }
    return out;
  }
  Vec3 vec3(const YAML::Node& n, const std::string& key, const std::string& who, std::optional<Vec3> def = {}) const {
    const YAML::Node v = n[key];
    if (!v) {
      if (def) return *def;
      fail(n, who + ": missing required key '" + key + "'");
    }
    const auto x = numbers(v, who + ": '" + key + "'");
    if (x.size() != 3) fail(v, who + ": '" + key + "' must have 3 components, got " + std::to_string(x.size()));
    return Vec3(x[0], x[1], x[2]);
  }
  MarkerRef marker(const YAML::Node& n, const std::string& key, const std::string& who) const {
    const std::string s = text(n, key, who);
    try {
      return MarkerRef::parse(s);
    } catch (const std::invalid_argument&) {
      fail(n[key], who + ": '" + key + "' must name a marker as body.marker, got '" + s + "'");
    }
  }
  // A function of time: a number, {constant}, {linear: [v0, rate]}, {polynomial: [...]},
  // {table: {t: [...], value: [...]}} (smooth cubic spline), {step: [t0, v0, t1, v1]}.
  // A function of time: its features (TimeFunction.h) go to the step control.
  TimeFunctionPtr function(const YAML::Node& n, const std::string& key, const std::string& who,
                           TimeFunctionPtr def = nullptr) const {
    TimeFunctionPtr f = parseFunction(n, key, who, def);
    if (f && f != def) f->features(features_);
    return f;
  }
  // A function of something else (a road profile of distance): no time features.
  TimeFunctionPtr profile(const YAML::Node& n, const std::string& key, const std::string& who) const {
    return parseFunction(n, key, who, nullptr);
  }
  const std::vector<TimeFeature>& features() const { return features_; }

  TimeFunctionPtr parseFunction(const YAML::Node& n, const std::string& key, const std::string& who,
                                TimeFunctionPtr def = nullptr) const {
    const YAML::Node v = n[key];
    if (!v) {
      if (def) return def;
      fail(n, who + ": missing required key '" + key + "'");
    }
    const std::string what = who + ": '" + key + "'";
    if (v.IsScalar()) return constant(number(n, key, who));
    if (!v.IsMap() || v.size() != 1) fail(v, what + " must be a number or one of constant, linear, polynomial, table, step, bump, lookup");
    const std::string kind = v.begin()->first.as<std::string>();
    const YAML::Node a = v.begin()->second;
    try {
      if (kind == "constant") {
        const double c = a.as<double>();
        if (!std::isfinite(c)) fail(a, what + ": constant must be a finite number");
        return constant(c);
      }
      if (kind == "linear") {
        const auto c = numbers(a, what + " linear");
        if (c.size() != 2) fail(a, what + ": linear needs [value at 0, rate]");
        return linear(c[0], c[1]);
      }
      if (kind == "polynomial") return std::make_shared<Polynomial>(numbers(a, what + " polynomial"));
      if (kind == "step") {
        const auto c = numbers(a, what + " step");
        if (c.size() != 4) fail(a, what + ": step needs [t0, value0, t1, value1]");
        return std::make_shared<SmoothStep>(c[0], c[1], c[2], c[3]);
      }
      if (kind == "lookup") {  // {lookup: {input: <function>, x: [...], y: [...]}}: y(x) at x = input(t)
        checkKeys(a, what + " lookup", {"input", "x", "y"});
        auto table = std::make_shared<CubicSpline>(numbers(a["x"], what + " lookup x"), numbers(a["y"], what + " lookup y"));
        return std::make_shared<Composition>(table, parseFunction(a, "input", what + " lookup"));
      }
      if (kind == "bump") {
        const auto c = numbers(a, what + " bump");
        if (c.size() != 3) fail(a, what + ": bump needs [start, length, height]");
        return std::make_shared<CosineBump>(c[0], c[1], c[2]);
      }
      if (kind == "table") {
        checkKeys(a, what + " table", {"t", "value"});
        return std::make_shared<CubicSpline>(numbers(a["t"], what + " table t"), numbers(a["value"], what + " table value"));
      }
    } catch (const std::invalid_argument& e) {
      fail(a, what + ": " + e.what());
    } catch (const YAML::Exception&) {
      fail(a, what + ": malformed " + kind);
    }
    fail(v.begin()->first, what + ": unknown function '" + kind + "' (constant, linear, polynomial, table, step)");
  }

 private:
  std::string file_;
  mutable std::vector<TimeFeature> features_;
};

Mat3 frameOf(const Reader& r, const YAML::Node& n, const std::string& who) {
  if (!n["z_axis"]) return Mat3::Identity();
  const Vec3 z = r.vec3(n, "z_axis", who);
  if (z.norm() < 1e-12) r.fail(n["z_axis"], who + ": z_axis must not be zero");
  return n["x_axis"] ? frameFromZX(z, r.vec3(n, "x_axis", who)) : frameFromZ(z);
}

// checkZero: placements (includes, URDF entries, part bodies) reject a zero rotation here;
// a body's own orientation is validated by the Body (with the element's place).
Quat orientationOf(const Reader& r, const YAML::Node& n, const std::string& who, bool checkZero = true) {
  const YAML::Node o = n["orientation"];
  if (!o) return Quat(1, 0, 0, 0);
  if (o.IsSequence()) {
    const auto p = r.numbers(o, who + ": 'orientation'");
    if (p.size() != 4) r.fail(o, who + ": 'orientation' as Euler parameters needs 4 values");
    const Quat q(p[0], p[1], p[2], p[3]);
    if (checkZero && !(q.norm() > 1e-12)) r.fail(o, who + ": 'orientation' Euler parameters must not all be zero");
    return q;
  }
  r.checkKeys(o, who + " orientation", {"axis", "angle"});
  const Vec3 axis = r.vec3(o, "axis", who);
  if (!(axis.norm() > 1e-12)) r.fail(o["axis"], who + ": orientation axis must not be zero");
  return quatFromAxisAngle(axis, r.number(o, "angle", who));
}

Mat3 inertiaOf(const Reader& r, const YAML::Node& n, const std::string& who) {
  const YAML::Node v = n["inertia"];
  if (!v) r.fail(n, who + ": missing required key 'inertia'");
  const auto x = r.numbers(v, who + ": 'inertia'");
  Mat3 J = Mat3::Zero();
  if (x.size() == 3) {
    J.diagonal() << x[0], x[1], x[2];
  } else if (x.size() == 6) {  // Ixx Iyy Izz Ixy Ixz Iyz
    J << x[0], x[3], x[4], x[3], x[1], x[5], x[4], x[5], x[2];
  } else {
    r.fail(v, who + ": 'inertia' needs 3 principal moments or 6 components (Ixx Iyy Izz Ixy Ixz Iyz)");
  }
  return J;
}

YAML::Node loadYaml(const std::string& path) {
  checkInputFile(path, "model file");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    throw InputError(path, e.mark.line + 1, e.mark.column + 1, "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(path, 0, 0, std::string("cannot read the model file: ") + e.what());
  }
}

// Composition: an included part's elements get a name prefix, its geometry is mirrored in y
// (optionally) and placed, and its references to bodies it does not define go to the bodies
// the include's `connect` map names (or keep their names). Done on the YAML tree, so the
// part then reads exactly like the including file's own elements.
// Parts nest by recursion; this bounds the stack a file can ask for.
constexpr std::size_t kMaxIncludeDepth = 64;

struct Placement {
  std::string prefix;
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero();
  bool mirror = false;
  std::map<std::string, std::string> connect;  // part body name -> model body name
  std::set<std::string> ownBodies;             // bodies the part defines
  std::set<std::string> ownElements;           // powertrain elements the part defines
};

YAML::Node seq3(const Vec3& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  n.SetStyle(YAML::EmitterStyle::Flow);
  for (int k = 0; k < 3; ++k) n.push_back(v[k]);
  return n;
}

class Composer {
 public:
  Composer(const Reader& r) : r_(r) {}

  // Expands root's `include` entries (recursively) into its sections.
  void expand(YAML::Node root, const std::string& file, std::vector<std::string>& stack) {
    const YAML::Node inc = root["include"];
    if (!inc) return;
    if (!inc.IsSequence()) r_.fail(inc, "'include' must be a list");
    for (const auto& entry : inc) {
      const Reader here(file);
      here.checkKeys(entry, "include entry", {"file", "prefix", "position", "orientation", "mirror_y", "connect"});
      std::filesystem::path f = here.text(entry, "file", "include entry");
      if (f.is_relative()) f = std::filesystem::path(file).parent_path() / f;
      const std::string abs = std::filesystem::weakly_canonical(f).string();
      if (std::find(stack.begin(), stack.end(), abs) != stack.end())
        here.fail(entry, "include entry: '" + f.string() + "' includes itself (cycle: " + [&] {
          std::string c;
          for (const auto& s : stack) c += std::filesystem::path(s).filename().string() + " -> ";
          return c + f.filename().string();
        }() + ")");
      if (!std::filesystem::exists(f)) here.fail(entry["file"], "include entry: '" + f.string() + "' does not exist");
      YAML::Node part = loadYaml(f.string());
      if (!part.IsMap()) Reader(f.string()).fail(part, "an included part must be a map");
      Reader(f.string()).checkKeys(part, "included part", {"odyn", "name", "ground", "bodies", "external_markers", "urdf",
                                                          "joints", "drivers", "forces", "powertrain", "include"});
      if (stack.size() >= kMaxIncludeDepth)
        here.fail(entry, "include entry: parts nested more than " + std::to_string(kMaxIncludeDepth) +
                             " levels deep (from " + std::filesystem::path(stack.front()).filename().string() + ")");
      stack.push_back(abs);
      expand(part, f.string(), stack);  // nested parts first, in their own frame
      stack.pop_back();
      Placement pl;
      pl.prefix = here.text(entry, "prefix", "include entry", std::string(""));
      pl.p = here.vec3(entry, "position", "include entry", Vec3::Zero());
      pl.R = rotationMatrix(orientationOf(here, entry, "include entry").normalized());
      pl.mirror = here.boolean(entry, "mirror_y", "include entry", false);
      if (const YAML::Node c = entry["connect"]) {
        if (!c.IsMap()) here.fail(c, "include entry: 'connect' must map part bodies to model bodies");
        for (const auto& kv : c) pl.connect[kv.first.as<std::string>()] = kv.second.as<std::string>();
      }
      if (part["bodies"])
        for (const auto& b : part["bodies"])
          if (b["name"]) pl.ownBodies.insert(b["name"].Scalar());
      if (part["powertrain"])
        for (const auto& e : part["powertrain"])
          if (e["name"]) pl.ownElements.insert(e["name"].Scalar());
      transform(part, pl);
      for (const char* section : {"bodies", "external_markers", "urdf", "joints", "drivers", "forces", "powertrain"}) {
        if (!part[section]) continue;
        if (!root[section]) root[section] = YAML::Node(YAML::NodeType::Sequence);
        for (const auto& e : part[section]) {
          YAML::Node copy(e);
          // Files the part refers to are relative to the part, not to the including model.
          for (const char* key : {"file", "tir"}) {
            const bool applies = (std::string(section) == "urdf" && std::string(key) == "file") ||
                                 (std::string(section) == "forces" && std::string(key) == "tir");
            if (applies && copy[key] && copy[key].IsScalar() && std::filesystem::path(copy[key].Scalar()).is_relative())
              copy[key] = std::filesystem::absolute(std::filesystem::path(f).parent_path() / copy[key].Scalar())
                              .lexically_normal()
                              .string();
          }
          root[section].push_back(copy);
        }
      }
      if (part["ground"] && part["ground"]["markers"]) {
        YAML::Node gm = part["ground"]["markers"];
        for (const auto& mk : gm) {
          YAML::Node em;
          em["body"] = "ground";
          em["marker"] = YAML::Node(mk);
          if (!root["external_markers"]) root["external_markers"] = YAML::Node(YAML::NodeType::Sequence);
          root["external_markers"].push_back(em);
        }
      }
    }
    root.remove("include");
  }

 private:
  Vec3 mirror(const Placement& pl, const Vec3& v) const { return pl.mirror ? Vec3(v.x(), -v.y(), v.z()) : v; }
  Vec3 point(const Placement& pl, const Vec3& v) const { return pl.R * mirror(pl, v) + pl.p; }
  Vec3 direction(const Placement& pl, const Vec3& v) const { return pl.R * mirror(pl, v); }

  std::string body(const Placement& pl, const std::string& b) const {
    if (b == "ground") return b;
    if (pl.ownBodies.count(b)) return pl.prefix + b;
    const auto it = pl.connect.find(b);
    return it == pl.connect.end() ? b : it->second;
  }
  std::string markerRef(const Placement& pl, const std::string& ref) const {
    const auto dot = ref.find('.');
    if (dot == std::string::npos) return ref;  // malformed: left for the reader to report
    const std::string b = ref.substr(0, dot), m = ref.substr(dot + 1);
    // Markers the part puts on bodies it does not own carry its prefix.
    return body(pl, b) + "." + (pl.ownBodies.count(b) ? m : pl.prefix + m);
  }

  void transformMarker(YAML::Node mk, const Placement& pl, bool global) const {
    if (mk["name"]) mk["name"] = (global ? pl.prefix : std::string()) + mk["name"].Scalar();
    const Reader& r = r_;
    if (mk["point_global"]) mk["point_global"] = seq3(point(pl, r.vec3(mk, "point_global", "marker")));
    if (mk["point"]) mk["point"] = seq3(global ? point(pl, r.vec3(mk, "point", "marker")) : mirror(pl, r.vec3(mk, "point", "marker")));
    const bool globalAxes = global || mk["point_global"];
    for (const char* ax : {"z_axis", "x_axis"})
      if (mk[ax]) mk[ax] = seq3(globalAxes ? direction(pl, r.vec3(mk, ax, "marker")) : mirror(pl, r.vec3(mk, ax, "marker")));
  }

  void transform(YAML::Node part, const Placement& pl) const {
    const Mat3 M = pl.mirror ? Vec3(1, -1, 1).asDiagonal().toDenseMatrix() : Mat3::Identity();
    // Strict: a section that is not a list, or an element without a name, is an error here
    // (it used to be dropped, or named after the prefix).
    for (const char* section : {"bodies", "joints", "drivers", "forces", "powertrain", "external_markers", "urdf"}) {
      const YAML::Node sec = part[section];
      if (!sec) continue;
      if (!sec.IsSequence()) r_.fail(sec, std::string("included part: '") + section + "' must be a list");
      if (std::string(section) == "external_markers" || std::string(section) == "urdf") continue;
      for (const auto& e : sec)
        if (!e.IsMap() || !e["name"] || !e["name"].IsScalar() || e["name"].Scalar().empty())
          r_.fail(e, std::string("included part: every entry of '") + section + "' needs a name");
    }
    if (part["bodies"])
      for (YAML::Node b : part["bodies"]) {
        b["name"] = pl.prefix + b["name"].Scalar();
        if (b["position"]) b["position"] = seq3(point(pl, r_.vec3(b, "position", "body")));
        if (b["velocity"]) b["velocity"] = seq3(direction(pl, r_.vec3(b, "velocity", "body")));
        const Mat3 A = rotationMatrix(orientationOf(r_, b, "body").normalized());
        const Quat q = quatFromMatrix(pl.R * M * A * M);  // a mirrored rotation is M A M
        YAML::Node o(YAML::NodeType::Sequence);
        o.SetStyle(YAML::EmitterStyle::Flow);
        for (int k = 0; k < 4; ++k) o.push_back(q[k]);
        b["orientation"] = o;
        if (b["inertia"] && pl.mirror) {
          const Mat3 J = M * inertiaOf(r_, b, "body") * M;
          YAML::Node in(YAML::NodeType::Sequence);
          in.SetStyle(YAML::EmitterStyle::Flow);
          for (double v : {J(0, 0), J(1, 1), J(2, 2), J(0, 1), J(0, 2), J(1, 2)}) in.push_back(v);
          b["inertia"] = in;
        }
        if (b["angular_velocity"] && pl.mirror)  // a pseudovector: -M w
          b["angular_velocity"] = seq3(-(M * r_.vec3(b, "angular_velocity", "body")));
        if (b["markers"])
          for (YAML::Node mk : b["markers"]) transformMarker(mk, pl, false);
      }
    if (part["ground"] && part["ground"]["markers"])
      for (YAML::Node mk : part["ground"]["markers"]) transformMarker(mk, pl, true);
    if (part["external_markers"])
      for (YAML::Node em : part["external_markers"]) {
        if (em["body"]) em["body"] = body(pl, em["body"].Scalar());
        if (em["marker"]) transformMarker(em["marker"], pl, true);
      }
    std::set<std::string> ownForces;
    if (part["forces"])
      for (const auto& f : part["forces"])
        if (f["name"]) ownForces.insert(f["name"].Scalar());
    for (const char* section : {"joints", "drivers", "forces"})
      if (part[section])
        for (YAML::Node e : part[section]) {
          if (e["name"]) e["name"] = pl.prefix + e["name"].Scalar();
          for (const char* k : {"i", "j", "marker", "hub"})
            if (e[k] && e[k].IsScalar()) e[k] = markerRef(pl, e[k].Scalar());
          if (e["direction"] && (!e["frame"] || e["frame"].Scalar() == "global"))
            e["direction"] = seq3(direction(pl, r_.vec3(e, "direction", "force")));
          // A mirrored tire is the other side's tire, and its hub axis now points the other way.
          if (pl.mirror && e["type"] && e["type"].Scalar() == "tire") {
            e["side"] = (e["side"] && e["side"].Scalar() == "right") ? "left" : "right";
            e["spin_axis"] = (e["spin_axis"] && e["spin_axis"].Scalar() == "right") ? "left" : "right";
          }
        }
    if (part["powertrain"])
      for (YAML::Node e : part["powertrain"]) {
        if (e["name"]) e["name"] = pl.prefix + e["name"].Scalar();
        for (const char* k : {"driver", "engine", "throttle", "clutch", "variator", "controller", "actuator", "input",
                              "output", "shaft", "wheels"})
          if (e[k] && e[k].IsScalar() && pl.ownElements.count(e[k].Scalar())) e[k] = pl.prefix + e[k].Scalar();
        // The driver's vehicle is an element, or a marker on a body.
        if (e["vehicle"] && e["vehicle"].IsScalar()) {
          const std::string v = e["vehicle"].Scalar();
          if (v.find('.') != std::string::npos) e["vehicle"] = markerRef(pl, v);
          else if (pl.ownElements.count(v)) e["vehicle"] = pl.prefix + v;
        }
        for (const char* side : {"left", "right"}) {
          for (const char* k : {"_hub", "_carrier"}) {
            const std::string key = std::string(side) + k;
            if (e[key] && e[key].IsScalar()) e[key] = markerRef(pl, e[key].Scalar());
          }
          const std::string reaction = std::string(side) + "_reaction";
          if (e[reaction] && e[reaction].IsScalar()) e[reaction] = body(pl, e[reaction].Scalar());
        }
        if (e["forces"] && e["forces"].IsSequence())
          for (std::size_t k = 0; k < e["forces"].size(); ++k)
            if (ownForces.count(e["forces"][k].Scalar())) e["forces"][k] = pl.prefix + e["forces"][k].Scalar();
      }
  }

  const Reader& r_;
};

}  // namespace

std::vector<ModelParameter> listParameters(const std::string& path) {
  YAML::Node root = loadYaml(path);
  Reader r(path);
  if (!root.IsMap()) r.fail(root, "the model file must be a map with keys such as bodies, joints, forces");
  std::vector<std::string> stack{std::filesystem::weakly_canonical(path).string()};
  Composer(r).expand(root, path, stack);
  std::vector<ModelParameter> out;
  for (const char* section : {"bodies", "joints", "drivers", "forces", "powertrain"}) {
    const YAML::Node seq = root[section];
    if (!seq || !seq.IsSequence()) continue;
    for (const auto& e : seq) {
      if (!e.IsMap() || !e["name"]) continue;
      for (const auto& kv : e) {
        double x = 0;
        if (kv.second.IsScalar()) {
          if (YAML::convert<double>::decode(kv.second, x))
            out.push_back({e["name"].Scalar(), kv.first.as<std::string>(), kv.second.Scalar()});
          continue;
        }
        if (!kv.second.IsSequence() || kv.second.size() == 0) continue;
        // A list of numbers, written back as a flow list "[a, b, c]".
        std::string list = "[";
        bool numeric = true;
        for (const auto& c : kv.second) {
          numeric = numeric && c.IsScalar() && YAML::convert<double>::decode(c, x);
          if (!numeric) break;
          list += (list.size() > 1 ? ", " : "") + c.Scalar();
        }
        if (numeric) out.push_back({e["name"].Scalar(), kv.first.as<std::string>(), list + "]"});
      }
    }
  }
  if (const YAML::Node sim = root["simulation"])
    for (const auto& kv : sim) {
      double x = 0;
      if (kv.second.IsScalar() && YAML::convert<double>::decode(kv.second, x))
        out.push_back({"simulation", kv.first.as<std::string>(), kv.second.Scalar()});
    }
  return out;
}

namespace {
LoadedModel readModelFile(const std::string& path, const std::vector<ParameterOverride>& overrides);
}  // namespace

// The one translation layer between the libraries the reader uses and the user: whatever
// escapes the reader (yaml-cpp's "bad conversion" or "invalid node", an allocation that
// fails) becomes an InputError naming the file, so no raw library text reaches a user.
LoadedModel loadModelFile(const std::string& path, const std::vector<ParameterOverride>& overrides) {
  try {
    return readModelFile(path, overrides);
  } catch (const Error&) {
    throw;  // odyn's own, already placed
  } catch (const YAML::Exception& e) {
    throw InputError(path, e.mark.is_null() ? 0 : e.mark.line + 1, e.mark.is_null() ? 0 : e.mark.column + 1,
                     "malformed model file: " + e.msg);
  } catch (const std::bad_alloc&) {
    throw InputError(path, 0, 0, "the model is too large to build in memory");
  } catch (const std::exception& e) {
    throw InputError(path, 0, 0, std::string("the model file could not be read: ") + e.what());
  }
}

namespace {
LoadedModel readModelFile(const std::string& path, const std::vector<ParameterOverride>& overrides) {
  YAML::Node root = loadYaml(path);
  Reader r(path);
  if (!root.IsMap()) r.fail(root, "the model file must be a map with keys such as bodies, joints, forces");
  {
    std::vector<std::string> stack{std::filesystem::weakly_canonical(path).string()};
    Composer(r).expand(root, path, stack);
  }
  r.checkKeys(root, "model", {"odyn", "name", "gravity", "ground", "bodies", "external_markers", "urdf", "joints",
                              "drivers", "forces", "powertrain", "simulation"});

  // Overrides: element.key=value applied to the tree (simulation.key for the settings).
  for (const auto& o : overrides) {
    bool applied = false;
    if (o.element == "simulation") {
      root["simulation"][o.key] = YAML::Load(o.value);
      applied = true;
    }
    for (const char* section : {"bodies", "joints", "drivers", "forces", "powertrain"}) {
      YAML::Node seq = root[section];
      if (!seq || !seq.IsSequence()) continue;
      for (YAML::Node e : seq)
        if (e.IsMap() && e["name"] && e["name"].Scalar() == o.element) {
          if (!e[o.key]) throw InputError(path, e.Mark().line + 1, e.Mark().column + 1,
                                          "override: element '" + o.element + "' has no key '" + o.key + "' in the file");
          e[o.key] = YAML::Load(o.value);
          applied = true;
        }
    }
    if (!applied) throw InputError(path, 0, 0, "override: no element named '" + o.element + "'");
  }

  LoadedModel out;
  out.name = root["name"] ? root["name"].Scalar() : std::filesystem::path(path).stem().string();
  out.model = std::make_unique<Model>();
  Model& m = *out.model;
  std::map<std::string, YAML::Mark> where;  // element name -> its place in the file
  std::set<std::string> names;
  auto named = [&](const YAML::Node& e, const char* section) {
    if (!e.IsMap()) r.fail(e, std::string(section) + ": each entry must be a map");
    const std::string n = r.text(e, "name", std::string(section) + " entry");
    if (!names.insert(n).second) r.fail(e["name"], std::string(section) + ": duplicate element name '" + n + "'");
    where[n] = e.Mark();
    return n;
  };
  auto sequence = [&](const char* key) {
    const YAML::Node s = root[key];
    if (s && !s.IsSequence()) r.fail(s, std::string("'") + key + "' must be a list");
    return s;
  };

  auto addMarkers = [&](Body& b, const YAML::Node& list, const std::string& who) {
    if (!list) return;
    if (!list.IsSequence()) r.fail(list, who + ": 'markers' must be a list");
    for (const auto& mk : list) {
      const std::string mw = who + " marker";
      r.checkKeys(mk, mw, {"name", "point", "point_global", "z_axis", "x_axis"});
      if (mk["point"] && mk["point_global"]) r.fail(mk, mw + ": give 'point' or 'point_global', not both");
      const std::string n = r.text(mk, "name", mw);
      try {
        if (mk["point_global"])
          // With point_global the axes are global too (model-format.md), as the composer
          // already takes them when it places a part.
          b.addMarkerGlobal(n, r.vec3(mk, "point_global", mw), frameOf(r, mk, mw));
        else
          b.addMarker(n, r.vec3(mk, "point", mw, Vec3::Zero()), frameOf(r, mk, mw));
      } catch (const ModelError& e) {
        r.fail(mk, e.what());
      }
    }
  };

  try {
    if (root["ground"]) {
      r.checkKeys(root["ground"], "ground", {"markers"});
      addMarkers(m.ground(), root["ground"]["markers"], "ground");
    }
    if (const YAML::Node bodies = sequence("bodies"))
      for (const auto& b : bodies) {
        const std::string n = named(b, "bodies");
        const std::string who = "body '" + n + "'";
        r.checkKeys(b, who, {"name", "mass", "inertia", "position", "orientation", "velocity", "angular_velocity", "markers"});
        BodyProperties p;
        p.mass = r.number(b, "mass", who);
        p.inertia = inertiaOf(r, b, who);
        p.position = r.vec3(b, "position", who, Vec3::Zero());
        p.orientation = orientationOf(r, b, who, false);
        p.velocity = r.vec3(b, "velocity", who, Vec3::Zero());
        p.angularVelocity = r.vec3(b, "angular_velocity", who, Vec3::Zero());
        if (n.find('.') != std::string::npos) r.fail(b["name"], who + ": body names must not contain '.'");
        Body& body = m.addBody(n, p);
        addMarkers(body, b["markers"], who);
      }
    // Markers a part puts on bodies it does not own (hardpoints on the chassis, ground points).
    if (const YAML::Node ext = sequence("external_markers"))
      for (const auto& em : ext) {
        r.checkKeys(em, "external marker", {"body", "marker"});
        const std::string bn = r.text(em, "body", "external marker");
        Body* b = bn == "ground" ? &m.ground() : m.findBody(bn);
        if (!b) r.fail(em, "external marker: body '" + bn + "' does not exist (connect it in the include entry)");
        YAML::Node list(YAML::NodeType::Sequence);
        list.push_back(em["marker"]);
        addMarkers(*b, list, "body '" + bn + "'");
      }
    // URDF mechanisms, placed on a body of this file (ground by default).
    if (const YAML::Node urdfs = sequence("urdf"))
      for (const auto& u : urdfs) {
        r.checkKeys(u, "urdf entry", {"file", "prefix", "base", "position", "orientation", "limits"});
        UrdfPlacement pl;
        pl.prefix = r.text(u, "prefix", "urdf entry", std::string(""));
        pl.base = r.text(u, "base", "urdf entry", std::string("ground"));
        pl.position = r.vec3(u, "position", "urdf entry", Vec3::Zero());
        pl.orientation = orientationOf(r, u, "urdf entry");
        const std::string limits = r.text(u, "limits", "urdf entry", std::string("reject"));
        if (limits != "reject" && limits != "ignore") r.fail(u["limits"], "urdf entry: 'limits' must be reject or ignore");
        pl.ignoreLimits = limits == "ignore";
        std::filesystem::path f = r.text(u, "file", "urdf entry");
        if (f.is_relative()) f = std::filesystem::path(path).parent_path() / f;
        try {
          addUrdf(m, f.string(), pl);
        } catch (const InputError& e) {
          r.fail(u, std::string("urdf entry: ") + e.what());
        } catch (const ModelError& e) {
          r.fail(u, std::string("urdf entry '") + f.string() + "': " + e.what());
        }
      }
    if (root["gravity"]) {
      const auto g = r.numbers(root["gravity"], "gravity");
      if (g.size() != 3) r.fail(root["gravity"], "gravity must have 3 components");
      m.add<Gravity>("gravity", Vec3(g[0], g[1], g[2]));
      where["gravity"] = root["gravity"].Mark();
    }
    if (const YAML::Node joints = sequence("joints"))
      for (const auto& j : joints) {
        const std::string n = named(j, "joints");
        const std::string type = r.text(j, "type", "joint '" + n + "'");
        const std::string who = type + " '" + n + "'";
        r.checkKeys(j, who, type == "distance" ? std::vector<std::string>{"name", "type", "i", "j", "length"}
                                               : std::vector<std::string>{"name", "type", "i", "j"});
        const MarkerRef I = r.marker(j, "i", who), J = r.marker(j, "j", who);
        if (type == "spherical") m.add<SphericalJoint>(n, I, J);
        else if (type == "revolute") m.add<RevoluteJoint>(n, I, J);
        else if (type == "cylindrical") m.add<CylindricalJoint>(n, I, J);
        else if (type == "translational") m.add<TranslationalJoint>(n, I, J);
        else if (type == "universal") m.add<UniversalJoint>(n, I, J);
        else if (type == "fixed") m.add<FixedJoint>(n, I, J);
        else if (type == "point_on_line") m.add<PointOnLineJoint>(n, I, J);
        else if (type == "distance") m.add<DistanceConstraint>(n, I, J, r.number(j, "length", who));
        else r.fail(j["type"], "joint '" + n + "': unknown type '" + type +
                                   "' (spherical, revolute, cylindrical, translational, universal, fixed, point_on_line, distance)");
      }
    if (const YAML::Node drivers = sequence("drivers"))
      for (const auto& d : drivers) {
        const std::string n = named(d, "drivers");
        const std::string type = r.text(d, "type", "driver '" + n + "'");
        const std::string who = type + " driver '" + n + "'";
        r.checkKeys(d, who, {"name", "type", "i", "j", "function"});
        const MarkerRef I = r.marker(d, "i", who), J = r.marker(d, "j", who);
        if (type == "rotation") m.add<RotationDriver>(n, I, J, r.function(d, "function", who));
        else if (type == "translation") m.add<TranslationDriver>(n, I, J, r.function(d, "function", who));
        else r.fail(d["type"], "driver '" + n + "': unknown type '" + type + "' (rotation, translation)");
      }
    if (const YAML::Node forces = sequence("forces"))
      for (const auto& f : forces) {
        const std::string n = named(f, "forces");
        const std::string type = r.text(f, "type", "force '" + n + "'");
        const std::string who = type + " '" + n + "'";
        if (type == "spring_damper") {
          r.checkKeys(f, who, {"name", "type", "i", "j", "stiffness", "damping", "free_length", "spring_table", "damper_table", "actuator"});
          SpringDamperParameters p;
          p.stiffness = r.number(f, "stiffness", who, 0.0);
          if (f["damping"] && f["damping"].IsMap()) {  // bilinear: {rebound: c, compression: c}
            r.checkKeys(f["damping"], who + " damping", {"rebound", "compression"});
            p.damping = r.number(f["damping"], "rebound", who + " damping");
            p.compressionDamping = r.number(f["damping"], "compression", who + " damping");
            if (!(p.compressionDamping >= 0)) r.fail(f["damping"], who + ": compression damping must be >= 0 N s/m");
          } else {
            p.damping = r.number(f, "damping", who, 0.0);
          }
          p.freeLength = r.number(f, "free_length", who, 0.0);
          auto table = [&](const char* key, const char* x) -> TimeFunctionPtr {
            const YAML::Node t = f[key];
            if (!t) return nullptr;
            r.checkKeys(t, who + " " + key, {x, "force"});
            try {
              return std::make_shared<CubicSpline>(r.numbers(t[x], who + " " + key), r.numbers(t["force"], who + " " + key));
            } catch (const std::invalid_argument& e) {
              r.fail(t, who + ": " + key + ": " + e.what());
            }
          };
          p.springTable = table("spring_table", "length");
          p.damperTable = table("damper_table", "velocity");
          if (f["actuator"]) p.actuator = r.function(f, "actuator", who);
          m.add<SpringDamper>(n, r.marker(f, "i", who), r.marker(f, "j", who), p);
        } else if (type == "rotational_spring_damper") {
          r.checkKeys(f, who, {"name", "type", "i", "j", "stiffness", "damping", "free_angle"});
          m.add<RotationalSpringDamper>(n, r.marker(f, "i", who), r.marker(f, "j", who), r.number(f, "stiffness", who, 0.0),
                                        r.number(f, "damping", who, 0.0), r.number(f, "free_angle", who, 0.0));
        } else if (type == "bushing") {
          r.checkKeys(f, who, {"name", "type", "i", "j", "stiffness", "damping", "rotational_stiffness", "rotational_damping"});
          BushingParameters p;
          p.translationalStiffness = r.vec3(f, "stiffness", who, Vec3::Zero());
          p.translationalDamping = r.vec3(f, "damping", who, Vec3::Zero());
          p.rotationalStiffness = r.vec3(f, "rotational_stiffness", who, Vec3::Zero());
          p.rotationalDamping = r.vec3(f, "rotational_damping", who, Vec3::Zero());
          m.add<Bushing>(n, r.marker(f, "i", who), r.marker(f, "j", who), p);
        } else if (type == "point_force" || type == "point_torque") {
          r.checkKeys(f, who, {"name", "type", "marker", "direction", "magnitude", "frame"});
          const std::string frame = r.text(f, "frame", who, std::string("global"));
          if (frame != "global" && frame != "marker") r.fail(f["frame"], who + ": 'frame' must be global or marker");
          const LoadFrame lf = frame == "global" ? LoadFrame::Global : LoadFrame::Marker;
          if (type == "point_force")
            m.add<PointForce>(n, r.marker(f, "marker", who), r.vec3(f, "direction", who), r.function(f, "magnitude", who), lf);
          else
            m.add<PointTorque>(n, r.marker(f, "marker", who), r.vec3(f, "direction", who), r.function(f, "magnitude", who), lf);
        } else if (type == "tire") {
          r.checkKeys(f, who, {"name", "type", "hub", "tir", "free_radius", "vertical_stiffness", "vertical_damping",
                               "rolling_resistance", "road_mu", "low_speed", "road_height", "road_profile", "side",
                               "spin_axis"});
          TireParameters p;
          bool tirRightSide = false;
          if (f["tir"]) {
            // Coefficients from a TIR file; the keys below override what it gives. road_mu,
            // when given, rescales LMUX and LMUY to that peak friction at FNOMIN.
            std::filesystem::path tir = r.text(f, "tir", who);
            if (tir.is_relative()) tir = std::filesystem::path(path).parent_path() / tir;
            TirData data;
            try {
              data = readTirFile(tir.string());
            } catch (const InputError& e) {
              r.fail(f["tir"], who + ": " + e.what());
            }
            p.mf = data.mf;
            if (data.unloadedRadius) p.freeRadius = *data.unloadedRadius;
            tirRightSide = data.rightSide;
            if (f["road_mu"]) {
              const double mu = r.number(f, "road_mu", who);
              p.mf.LMUX = mu / std::abs(p.mf.PDX1);
              p.mf.LMUY = mu / std::abs(p.mf.PDY1);
            }
            if (data.verticalStiffness) p.verticalStiffness = *data.verticalStiffness;
            if (data.verticalDamping) p.verticalDamping = *data.verticalDamping;
            if (data.rollingResistance) p.rollingResistance = *data.rollingResistance;
          } else {
            p.mf = pacejka2006_205_60R15(r.number(f, "road_mu", who, 0.85));
          }
          p.freeRadius = r.number(f, "free_radius", who, p.freeRadius);
          p.verticalStiffness = r.number(f, "vertical_stiffness", who, p.verticalStiffness);
          p.verticalDamping = r.number(f, "vertical_damping", who, p.verticalDamping);
          p.rollingResistance = r.number(f, "rolling_resistance", who, p.rollingResistance);
          p.lowSpeed = r.number(f, "low_speed", who, p.lowSpeed);
          p.roadHeight = r.number(f, "road_height", who, 0.0);
          if (f["road_profile"]) p.roadProfile = r.profile(f, "road_profile", who);
          const std::string side = r.text(f, "side", who, std::string("left"));
          if (side != "left" && side != "right") r.fail(f["side"], who + ": side must be left or right, got '" + side + "'");
          p.mirrored = (side == "right") != tirRightSide;  // the data are mirrored when they are for the other side
          const std::string axis = r.text(f, "spin_axis", who, std::string("left"));
          if (axis != "left" && axis != "right")
            r.fail(f["spin_axis"], who + ": spin_axis must be left or right, got '" + axis + "'");
          p.spinAxisRight = axis == "right";
          m.add<Tire>(n, r.marker(f, "hub", who), p);
        } else if (type == "brake") {
          r.checkKeys(f, who, {"name", "type", "i", "j", "torque", "smoothing_speed"});
          m.add<Brake>(n, r.marker(f, "i", who), r.marker(f, "j", who), r.function(f, "torque", who),
                       r.number(f, "smoothing_speed", who, 0.5));
        } else if (type == "aero_drag") {
          r.checkKeys(f, who, {"name", "type", "marker", "drag_coefficient", "frontal_area", "air_density"});
          AeroDragParameters p;
          p.dragCoefficient = r.number(f, "drag_coefficient", who, p.dragCoefficient);
          p.frontalArea = r.number(f, "frontal_area", who, p.frontalArea);
          p.airDensity = r.number(f, "air_density", who, p.airDensity);
          m.add<AeroDrag>(n, r.marker(f, "marker", who), p);
        } else if (type == "vehicle_sensor") {
          r.checkKeys(f, who, {"name", "type", "marker"});
          m.add<VehicleSensor>(n, r.marker(f, "marker", who));
        } else if (type == "joint_torque") {
          r.checkKeys(f, who, {"name", "type", "i", "j", "torque"});
          m.add<JointTorque>(n, r.marker(f, "i", who), r.marker(f, "j", who), r.function(f, "torque", who));
        } else {
          r.fail(f["type"], "force '" + n + "': unknown type '" + type +
                                "' (spring_damper, rotational_spring_damper, bushing, point_force, point_torque, joint_torque, tire, brake, aero_drag, vehicle_sensor)");
        }
      }
    if (const YAML::Node pt = sequence("powertrain"))
      for (const auto& e : pt) {
        const std::string n = named(e, "powertrain");
        const std::string type = r.text(e, "type", "powertrain element '" + n + "'");
        const std::string who = type + " '" + n + "'";
        auto keys = [&](std::vector<std::string> k) {
          k.push_back("name");
          k.push_back("type");
          r.checkKeys(e, who, k);
        };
        // A driven wheel of the final drive or the half-shafts: "<side>_hub", "_carrier", "_reaction".
        auto wheel = [&](const char* side) {
          const std::string s = side;
          return DrivenWheel{r.marker(e, s + "_hub", who), r.marker(e, s + "_carrier", who),
                             r.text(e, s + "_reaction", who, std::string(""))};
        };
        if (type == "shaft") {
          keys({"inertia", "viscous_loss", "initial_speed"});
          m.add<Shaft>(n, r.number(e, "inertia", who), r.number(e, "viscous_loss", who, 0.0), r.number(e, "initial_speed", who, 0.0));
        } else if (type == "torque_source") {
          keys({"shaft", "torque"});
          m.add<TorqueSource>(n, r.text(e, "shaft", who), r.function(e, "torque", who));
        } else if (type == "gear") {
          keys({"input", "output", "ratio", "efficiency"});
          m.add<GearTie>(n, r.text(e, "input", who), r.text(e, "output", who), r.number(e, "ratio", who), r.number(e, "efficiency", who, 1.0));
        } else if (type == "driver") {
          keys({"pedal", "brake", "speed_target", "kp", "ki", "vehicle"});
          DriverParameters p;
          if (e["pedal"]) p.pedal = r.function(e, "pedal", who);
          if (e["brake"]) p.brake = r.function(e, "brake", who);
          if (e["speed_target"]) p.speedTarget = r.function(e, "speed_target", who);
          p.kp = r.number(e, "kp", who, p.kp);
          p.ki = r.number(e, "ki", who, p.ki);
          p.vehicle = r.text(e, "vehicle", who, std::string(""));
          m.add<Driver>(n, p);
        } else if (type == "throttle") {
          keys({"driver", "engine", "time_constant", "idle_speed_rpm"});
          ThrottleParameters p;
          p.timeConstant = r.number(e, "time_constant", who, p.timeConstant);
          p.idleSpeedRpm = r.number(e, "idle_speed_rpm", who, p.idleSpeedRpm);
          m.add<ThrottleActuator>(n, p, r.text(e, "driver", who), r.text(e, "engine", who));
        } else if (type == "engine") {
          keys({"throttle", "inertia", "torque_time_constant", "displacement", "initial_speed_rpm", "torque_map"});
          EngineParameters p;
          p.inertia = r.number(e, "inertia", who, p.inertia);
          p.torqueTimeConstant = r.number(e, "torque_time_constant", who, p.torqueTimeConstant);
          p.displacement = r.number(e, "displacement", who, p.displacement);
          p.initialSpeedRpm = r.number(e, "initial_speed_rpm", who, p.initialSpeedRpm);
          if (const YAML::Node tm = e["torque_map"]) {
            r.checkKeys(tm, who + " torque_map", {"throttle", "speed_rpm", "torque"});
            std::vector<std::vector<double>> z;
            if (!tm["torque"] || !tm["torque"].IsSequence()) r.fail(tm, who + ": torque_map needs a 'torque' list of rows");
            for (const auto& row : tm["torque"]) z.push_back(r.numbers(row, who + ": torque_map row"));
            try {
              p.torqueMap = Table2D(r.numbers(tm["throttle"], who + ": torque_map throttle"),
                                    r.numbers(tm["speed_rpm"], who + ": torque_map speed_rpm"), z);
            } catch (const std::invalid_argument& ex) {
              r.fail(tm, who + ": torque_map: " + ex.what());
            }
          }
          m.add<Engine>(n, p, r.text(e, "throttle", who));
        } else if (type == "clutch_actuator") {
          keys({"engine", "clutch", "time_constant", "max_pressure"});
          ClutchActuatorParameters p;
          p.timeConstant = r.number(e, "time_constant", who, p.timeConstant);
          p.maxPressure = r.number(e, "max_pressure", who, p.maxPressure);
          m.add<ClutchActuator>(n, p, r.text(e, "engine", who), r.text(e, "clutch", who));
        } else if (type == "wet_clutch") {
          keys({"input", "output", "input_port", "output_port", "mu", "faces", "outer_radius", "inner_radius", "actuator", "pressure"});
          WetClutchParameters p;
          p.friction = r.number(e, "mu", who, p.friction);
          p.faces = r.integer(e, "faces", who, p.faces);
          p.outerRadius = r.number(e, "outer_radius", who, p.outerRadius);
          p.innerRadius = r.number(e, "inner_radius", who, p.innerRadius);
          p.actuator = r.text(e, "actuator", who, std::string(""));
          p.fixedPressure = r.number(e, "pressure", who, 0.0);
          m.add<WetClutch>(n, p, r.text(e, "input", who), r.text(e, "output", who), r.text(e, "input_port", who, std::string("")),
                           r.text(e, "output_port", who, std::string("")));
        } else if (type == "ratio_controller") {
          keys({"driver", "clutch", "variator", "min_ratio", "max_ratio"});
          RatioControllerParameters p = defaultRatioController();
          p.minRatio = r.number(e, "min_ratio", who, p.minRatio);
          p.maxRatio = r.number(e, "max_ratio", who, p.maxRatio);
          m.add<RatioController>(n, p, r.text(e, "driver", who), r.text(e, "clutch", who), r.text(e, "variator", who));
        } else if (type == "cvt_variator") {
          keys({"controller", "primary_inertia", "secondary_inertia", "time_constant", "efficiency", "min_ratio", "max_ratio",
                "initial_ratio", "target_ratio"});
          VariatorParameters p;
          p.controller = r.text(e, "controller", who, std::string(""));
          p.primaryInertia = r.number(e, "primary_inertia", who, p.primaryInertia);
          p.secondaryInertia = r.number(e, "secondary_inertia", who, p.secondaryInertia);
          p.timeConstant = r.number(e, "time_constant", who, p.timeConstant);
          p.efficiency = r.number(e, "efficiency", who, p.efficiency);
          p.minRatio = r.number(e, "min_ratio", who, p.minRatio);
          p.maxRatio = r.number(e, "max_ratio", who, p.maxRatio);
          p.initialRatio = r.number(e, "initial_ratio", who, p.initialRatio);
          p.fixedTarget = r.number(e, "target_ratio", who, p.fixedTarget);
          m.add<Variator>(n, p);
        } else if (type == "final_drive") {
          keys({"input", "input_port", "wheels", "ratio", "efficiency"});
          m.add<FinalDrive>(n, r.text(e, "input", who), r.text(e, "input_port", who, std::string("")), r.text(e, "wheels", who),
                            r.number(e, "ratio", who, 3.611), r.number(e, "efficiency", who, 0.97));
        } else if (type == "wheel_final_drive") {
          keys({"input", "input_port", "ratio", "efficiency", "left_hub", "left_carrier", "left_reaction", "right_hub",
                "right_carrier", "right_reaction"});
          m.add<WheelFinalDrive>(n, r.text(e, "input", who), r.text(e, "input_port", who, std::string("")), wheel("left"),
                                 wheel("right"), r.number(e, "ratio", who, 3.611), r.number(e, "efficiency", who, 0.97));
        } else if (type == "work_meter") {
          keys({"forces"});
          std::vector<std::string> names;
          if (e["forces"] && !e["forces"].IsSequence()) r.fail(e["forces"], who + ": 'forces' must be a list of force element names");
          if (e["forces"]) {
            for (const auto& f : e["forces"]) names.push_back(f.as<std::string>());
          } else {
            for (const auto& f : m.forces()) names.push_back(f->name());
          }
          m.add<WorkMeter>(n, std::move(names));
        } else if (type == "half_shafts") {
          keys({"input", "input_port", "stiffness", "damping", "left_hub", "left_carrier", "left_reaction", "right_hub",
                "right_carrier", "right_reaction"});
          m.add<HalfShafts>(n, r.text(e, "input", who), r.text(e, "input_port", who, std::string("")), wheel("left"),
                            wheel("right"), r.number(e, "stiffness", who, 8000.0), r.number(e, "damping", who, 20.0));
        } else if (type == "lumped_vehicle") {
          keys({"driver", "mass", "drag_coefficient", "frontal_area", "rolling_resistance", "grade", "tire_radius",
                "wheel_inertia", "road_mu", "rigid_tire", "initial_speed"});
          LumpedVehicleParameters p;
          p.mass = r.number(e, "mass", who, p.mass);
          p.dragCoefficient = r.number(e, "drag_coefficient", who, p.dragCoefficient);
          p.frontalArea = r.number(e, "frontal_area", who, p.frontalArea);
          p.rollingResistance = r.number(e, "rolling_resistance", who, p.rollingResistance);
          p.grade = r.number(e, "grade", who, p.grade);
          p.tireRadius = r.number(e, "tire_radius", who, p.tireRadius);
          p.wheelInertia = r.number(e, "wheel_inertia", who, p.wheelInertia);
          p.D = r.number(e, "road_mu", who, p.D);
          p.rigidTire = r.boolean(e, "rigid_tire", who, false);
          p.initialSpeed = r.number(e, "initial_speed", who, 0.0);
          m.add<LumpedVehicle>(n, p, r.text(e, "driver", who, std::string("")));
        } else {
          r.fail(e["type"], "powertrain element '" + n + "': unknown type '" + type + "'");
        }
      }
    if (const YAML::Node s = root["simulation"]) {
      r.checkKeys(s, "simulation", {"integrator", "t_end", "output_interval", "rtol", "atol", "settle", "initial_speed",
                                    "max_step", "initial_step", "max_wall_time"});
      SimulationSettings& ss = out.simulation;
      ss.integrator = r.text(s, "integrator", "simulation", ss.integrator);
      if (ss.integrator != "pece" && ss.integrator != "ida" && ss.integrator != "ida-dense")
        r.fail(s["integrator"], "simulation: integrator must be pece, ida or ida-dense, got '" + ss.integrator + "'");
      ss.tEnd = r.number(s, "t_end", "simulation", ss.tEnd);
      ss.outputInterval = r.number(s, "output_interval", "simulation", ss.outputInterval);
      ss.rtol = r.number(s, "rtol", "simulation", ss.rtol);
      ss.atol = r.number(s, "atol", "simulation", ss.atol);
      ss.settle = r.boolean(s, "settle", "simulation", ss.settle);
      ss.initialSpeed = r.number(s, "initial_speed", "simulation", ss.initialSpeed);
      if (s["max_step"]) {
        ss.maxStep = r.number(s, "max_step", "simulation");
        if (!(ss.maxStep > 0)) r.fail(s["max_step"], "simulation: max_step must be > 0");
      }
      ss.initialStep = r.number(s, "initial_step", "simulation", ss.initialStep);
      if (!(ss.initialStep >= 0)) r.fail(s["initial_step"], "simulation: initial_step must be >= 0");
      ss.maxWallTime = r.number(s, "max_wall_time", "simulation", ss.maxWallTime);
      if (!(ss.maxWallTime >= 0)) r.fail(s["max_wall_time"], "simulation: max_wall_time must be >= 0 (0: no limit)");
      if (!(ss.tEnd >= 0) || !(ss.outputInterval > 0) || (s["rtol"] && !(ss.rtol > 0)) || (s["atol"] && !(ss.atol > 0)))
        r.fail(s, "simulation: t_end must be >= 0 and output_interval, rtol, atol > 0");
    }
  } catch (const ModelError& e) {
    // Element data the model rejects while it is being built (a duplicate marker, ...).
    const auto it = where.find(e.element());
    if (it != where.end()) r.fail(it->second, e.what());
    throw InputError(path, 0, 0, e.what());
  }
  for (const TimeFeature& f : r.features()) m.addInputFeature(f);
  // The model's own validation pass (references, parameters), placed at the element.
  try {
    m.finalize();
  } catch (const ModelError& e) {
    const auto it = where.find(e.element());
    if (it != where.end()) r.fail(it->second, e.what());
    throw InputError(path, 0, 0, e.what());
  }
  return out;
}
}  // namespace

}  // namespace odyn
