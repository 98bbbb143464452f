#pragma once
// Body: a rigid body in absolute coordinates (centre of mass r, Euler parameters p).
#include <map>
#include <string>

#include "odyn/core/PObject.h"
#include "odyn/core/Types.h"
#include "odyn/multibody/Marker.h"

namespace odyn {

/// Mass and inertia data and initial state of a rigid body. The body frame has its origin
/// at the centre of mass.
struct BodyProperties {
  double mass = 1.0;                     ///< kg, > 0
  Mat3 inertia = Mat3::Identity();       ///< kg m^2 about the CoM in the body frame; SPD
  Vec3 position = Vec3::Zero();          ///< initial CoM position, global (m)
  Quat orientation = Quat(1, 0, 0, 0);   ///< initial Euler parameters (normalised on use)
  Vec3 velocity = Vec3::Zero();          ///< initial CoM velocity, global (m/s)
  Vec3 angularVelocity = Vec3::Zero();   ///< initial angular velocity, body frame (rad/s)
};

class Body : public PObject {
 public:
  /// A moving rigid body.
  Body(std::string name, const BodyProperties& properties);
  std::string_view kind() const override { return isGround() ? "ground" : "body"; }

  /// The ground: fixed, no coordinates. Every model owns exactly one, named "ground".
  static constexpr const char* kGroundName = "ground";
  bool isGround() const { return ground_; }

  /// Adds a body-fixed marker; point in the body frame (from the CoM), frame columns f,g,h.
  /// Throws ModelError on a duplicate name or a frame that is not a proper rotation.
  Marker& addMarker(const std::string& name, const Vec3& point,
                    const Mat3& frame = Mat3::Identity());
  /// Adds a marker whose position and orientation are given in global coordinates at the
  /// body's initial pose (convenient for hardpoint data).
  Marker& addMarkerGlobal(const std::string& name, const Vec3& point_global,
                          const Mat3& frame_global = Mat3::Identity());
  const Marker* findMarker(const std::string& name) const;
  const std::map<std::string, Marker>& markers() const { return markers_; }

  const BodyProperties& properties() const { return props_; }
  double mass() const { return props_.mass; }
  const Mat3& inertia() const { return props_.inertia; }

  /// Position of this body in the model's body list; 0 is ground, movers count from 1.
  int index() const { return index_; }
  /// Offset of this body's 7 coordinates in q, or -1 for ground.
  int coordinateOffset() const { return ground_ ? -1 : kCoordsPerBody * (index_ - 1); }
  /// Offset of this body's 6 velocities in v, or -1 for ground.
  int velocityOffset() const { return ground_ ? -1 : kVelsPerBody * (index_ - 1); }

  /// Checks mass, inertia (symmetric, positive definite, triangle inequality), orientation.
  void initialize() override;

 private:
  friend class Model;
  struct GroundTag {};
  explicit Body(GroundTag);
  BodyProperties props_;
  bool ground_ = false;
  int index_ = -1;
  std::map<std::string, Marker> markers_;
};

}  // namespace odyn
