#pragma once
// Marker: a named body-fixed point and frame that joints and forces attach to.
#include <string>

#include "odyn/core/MarkerRef.h"
#include "odyn/core/Types.h"

namespace odyn {

class Body;

struct Marker {
  std::string name;
  const Body* body = nullptr;
  /// Origin, in the body frame (m), relative to the body's centre of mass.
  Vec3 point = Vec3::Zero();
  /// Orientation: columns are the marker's f, g, h axes in the body frame (orthonormal).
  Mat3 frame = Mat3::Identity();

  Vec3 axisF() const { return frame.col(0); }
  Vec3 axisG() const { return frame.col(1); }
  /// The joint axis of revolute, cylindrical and translational joints.
  Vec3 axisH() const { return frame.col(2); }
};

}  // namespace odyn
