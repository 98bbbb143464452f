#include "odyn/io/ObjMesh.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "odyn/core/Error.h"
#include "odyn/core/InputFile.h"

namespace odyn {

namespace {

// The vertex index of a face entry "a", "a/t", "a/t/n" or "a//n" (1-based, or negative
// from the end), as a 0-based index.
int faceIndex(const std::string& entry, int numVertices, const std::string& path, int line) {
  const std::string head = entry.substr(0, entry.find('/'));
  std::size_t used = 0;
  long k = 0;
  try {
    k = std::stol(head, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != head.size()) throw InputError(path, line, 0, "face entry '" + entry + "' is not a vertex index");
  const long i = k > 0 ? k - 1 : numVertices + k;
  if (k == 0 || i < 0 || i >= numVertices)
    throw InputError(path, line, 0, "face index " + head + " is out of range (" + std::to_string(numVertices) + " vertices so far)");
  return static_cast<int>(i);
}

}  // namespace

ObjMesh readObjMesh(const std::string& path) {
  checkInputFile(path, "mesh file");
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, 0, "cannot open the mesh file");
  ObjMesh mesh;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    std::istringstream ls(text);
    std::string tag;
    if (!(ls >> tag) || tag[0] == '#') continue;
    if (tag == "v") {
      Vec3 p;
      if (!(ls >> p.x() >> p.y() >> p.z()) || !p.allFinite()) throw InputError(path, line, 0, "a vertex needs three finite numbers");
      mesh.vertices.push_back(p);
    } else if (tag == "f") {
      std::vector<int> face;
      std::string entry;
      const int n = static_cast<int>(mesh.vertices.size());
      while (ls >> entry) face.push_back(faceIndex(entry, n, path, line));
      if (face.size() < 3) throw InputError(path, line, 0, "a face needs at least three vertices");
      for (std::size_t k = 1; k + 1 < face.size(); ++k) mesh.triangles.push_back({face[0], face[k], face[k + 1]});
    }
  }
  if (mesh.triangles.empty()) throw InputError(path, 0, 0, "the mesh file has no faces");
  return mesh;
}

}  // namespace odyn
