#pragma once
// VisualShape: geometry drawn for a body in animations and reports. It never enters the
// dynamics: mass and inertia are the body's own data, whatever its shapes look like.
#include <array>
#include <vector>

#include "odyn/core/Types.h"

namespace odyn {

class Body;

struct VisualShape {
  enum class Type { Box, Cylinder, Sphere, Mesh };
  Type type = Type::Box;
  /// Box: edge lengths along the shape's x, y, z. Cylinder: (radius, radius, length), its
  /// axis the shape's z. Sphere: (radius, radius, radius).
  Vec3 size = Vec3::Ones();
  /// The shape's origin (its centre) and axes in the body frame. The axes may be a
  /// reflection (a mesh of a part mirrored in y): the writer then reverses its triangles.
  Vec3 position = Vec3::Zero();
  Mat3 axes = Mat3::Identity();
  Vec3 color = Vec3(0.62, 0.64, 0.68);  ///< linear RGB in [0, 1]
  /// Mesh: vertices in the shape's frame (already scaled) and counter-clockwise triangles.
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// A shape an element draws on a body (a tire's wheel on its hub body).
struct BodyShape {
  const Body* body = nullptr;
  VisualShape shape;
};


}  // namespace odyn
