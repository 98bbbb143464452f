#pragma once
// Body: a rigid body in absolute coordinates (centre of mass r, Euler parameters p), or a
// point mass (r only: no orientation, no inertia).
#include <map>
#include <string>
#include <vector>

#include "odyn/core/PObject.h"
#include "odyn/core/Types.h"
#include "odyn/multibody/Marker.h"
#include "odyn/multibody/VisualShape.h"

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

/// Mass and initial state of a point mass.
struct PointMassProperties {
  double mass = 1.0;                ///< kg, > 0
  Vec3 position = Vec3::Zero();     ///< initial position, global (m)
  Vec3 velocity = Vec3::Zero();     ///< initial velocity, global (m/s)
};

class Body : public PObject {
 public:
  /// A moving rigid body.
  Body(std::string name, const BodyProperties& properties);
  /// A point mass: 3 coordinates and 3 velocities, its frame parallel to the global one for
  /// ever, its markers at its centre. Constraints and forces treat it as a body whose
  /// rotation is fixed; an element that would turn it (a torque) is rejected at finalize.
  Body(std::string name, const PointMassProperties& properties);
  std::string_view kind() const override { return isGround() ? "ground" : pointMass_ ? "point_mass" : "body"; }

  /// The ground: fixed, no coordinates. Every model owns exactly one, named "ground".
  static constexpr const char* kGroundName = "ground";
  bool isGround() const { return ground_; }
  /// False for a point mass and for ground: the body has no rotational coordinates.
  bool rotates() const { return !ground_ && !pointMass_; }
  bool isPointMass() const { return pointMass_; }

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

  /// Geometry drawn for the body (animations, reports); none: the writer draws its markers.
  void addShape(const VisualShape& shape) { shapes_.push_back(shape); }
  const std::vector<VisualShape>& shapes() const { return shapes_; }

  const BodyProperties& properties() const { return props_; }
  double mass() const { return props_.mass; }
  const Mat3& inertia() const { return props_.inertia; }

  /// Position of this body in the model's body list; 0 is ground, movers count from 1.
  int index() const { return index_; }
  /// Offset of this body's coordinates in q ([r, p], 7; a point mass [r], 3), or -1 for ground.
  int coordinateOffset() const { return coordinateOffset_; }
  /// Offset of this body's velocities in v ([rdot, omega'], 6; a point mass [rdot], 3), or -1.
  int velocityOffset() const { return velocityOffset_; }
  /// Number of coordinates (7, 3 for a point mass, 0 for ground) and of velocities (6, 3, 0).
  int numCoordinates() const { return ground_ ? 0 : pointMass_ ? kCoordsPerPointMass : kCoordsPerBody; }
  int numVelocities() const { return ground_ ? 0 : pointMass_ ? kCoordsPerPointMass : kVelsPerBody; }
  /// Index of this body's Euler-parameter normalization among the rotating bodies, or -1.
  int normalizationIndex() const { return normalizationIndex_; }

  /// Checks mass, inertia (symmetric, positive definite, triangle inequality), orientation.
  void initialize() override;

 private:
  friend class Model;
  struct GroundTag {};
  explicit Body(GroundTag);
  BodyProperties props_;
  bool ground_ = false;
  bool pointMass_ = false;
  int index_ = -1;
  int coordinateOffset_ = -1, velocityOffset_ = -1, normalizationIndex_ = -1;
  std::map<std::string, Marker> markers_;
  std::vector<VisualShape> shapes_;
};

}  // namespace odyn
