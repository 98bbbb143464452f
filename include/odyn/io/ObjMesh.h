#pragma once
// Wavefront OBJ meshes for body shapes: vertices (`v x y z`) and faces (`f a b c ...`, any
// of the a, a/t, a/t/n, a//n forms, negative indices counted from the end), polygons split
// into fans. Everything else (normals, texture coordinates, groups, materials) is skipped:
// the animation writer computes its own flat normals.
#include <array>
#include <string>
#include <vector>

#include "odyn/core/Types.h"

namespace odyn {

struct ObjMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// Reads `path`; throws InputError naming the file and line of a malformed entry, an index
/// out of range, or a file without faces.
ObjMesh readObjMesh(const std::string& path);

}  // namespace odyn
