#include "odyn/vehicle/VehicleSensor.h"

#include <array>
#include <cmath>

#include "odyn/elements/ElementRegistry.h"
#include "odyn/elements/ElementDirectory.h"
#include "odyn/multibody/Body.h"
#include "odyn/multibody/Force.h"

namespace odyn {

namespace {
struct Channel {
  const char* name;
  const char* unit;
};
constexpr std::array<Channel, 13> kChannels{{{"speed", "m/s"},
                                              {"speed_kmh", "km/h"},
                                              {"lateral_velocity", "m/s"},
                                              {"ax", "m/s^2"},
                                              {"ay", "m/s^2"},
                                              {"yaw_rate", "rad/s"},
                                              {"yaw", "rad"},
                                              {"pitch", "rad"},
                                              {"roll", "rad"},
                                              {"slip_angle", "rad"},
                                              {"x", "m"},
                                              {"y", "m"},
                                              {"z", "m"}}};
}  // namespace

VehicleSensor::VehicleSensor(std::string name, MarkerRef marker) : Sensor(std::move(name)), ref_(std::move(marker)) {}

void VehicleSensor::resolveReferences(const ElementDirectory& model) {
  m_ = &model.resolveMarker(ref_, *this);
  if (m_->body->isGround()) fail("the marker must be on the vehicle body, not on ground");
}

int VehicleSensor::numChannels() const { return static_cast<int>(kChannels.size()); }
std::string VehicleSensor::channelName(int k) const { return kChannels[static_cast<std::size_t>(k)].name; }
std::string VehicleSensor::channelUnit(int k) const { return kChannels[static_cast<std::size_t>(k)].unit; }

double VehicleSensor::channelValue(const KinematicsView& kin, double, int k) const {
  const BodyKinematics& b = kin.of(*m_->body);
  const Mat3 frame = b.A * m_->frame;  // marker axes, global
  const Vec3 fx = frame.col(0), fy = frame.col(1), fz = frame.col(2);
  // Heading frame: x along the marker's x on the road plane, z up.
  Vec3 hx(fx.x(), fx.y(), 0.0);
  hx = hx.norm() > 0 ? Vec3(hx.normalized()) : Vec3::UnitX();
  const Vec3 hz = Vec3::UnitZ(), hy = hz.cross(hx);
  const Vec3 v = b.pointVelocity(m_->point);
  switch (k) {
    case 0: return v.dot(hx);
    case 1: return 3.6 * v.dot(hx);
    case 2: return v.dot(hy);
    case 3:
    case 4: {
      const Vec3 a = kin.pointAcceleration(b, m_->point);
      return a.dot(k == 3 ? hx : hy);
    }
    case 5: return b.omegaGlobal().dot(hz);
    case 6: return std::atan2(fx.y(), fx.x());
    case 7: return -std::asin(std::clamp(fx.z(), -1.0, 1.0));  // ISO 8855: nose down positive
    case 8: return std::atan2(fy.z(), fz.z());                 // right side down positive
    case 9: {
      const double vx = v.dot(hx), vy = v.dot(hy);
      return std::hypot(vx, vy) > 0.1 ? std::atan2(vy, vx) : 0.0;
    }
    default: return b.pointPosition(m_->point)[k - 10];
  }
}

}  // namespace odyn

// ---- Model-file kinds ------------------------------------------------------------------
namespace odyn {

void registerVehicleSensorKinds(ElementRegistry& r) {
  r.add({"sensors", "vehicle_sensor", "vehicle-level output channels (ISO 8855) of a chassis marker; no load",
         {{"marker", KeyType::Marker, "", "", "on the chassis, x forward, z up"}},
         [](const ElementInput& in) { return makeElement<VehicleSensor>(in.name(), in.marker("marker")); }});
}

}  // namespace odyn
