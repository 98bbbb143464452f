#pragma once
// VehicleSensor: the vehicle-level output channels of a marker on the chassis (x forward,
// z up), in the heading frame of ISO 8855's intermediate axes (x along the marker's x axis
// projected on the road plane, z up): speed, lateral velocity, longitudinal and lateral
// acceleration, yaw rate, yaw, pitch, roll, body slip angle and position. It applies no load.
// The accelerations need the body accelerations in the view (result output supplies them).
// It is a Sensor: it applies no load and is not among the model's forces.
#include "odyn/multibody/Sensor.h"

namespace odyn {

class VehicleSensor final : public Sensor {
 public:
  VehicleSensor(std::string name, MarkerRef marker);
  std::string_view kind() const override { return "vehicle_sensor"; }
  void resolveReferences(const ElementDirectory& model) override;
  int numChannels() const override;
  std::string channelName(int k) const override;
  std::string channelUnit(int k) const override;
  double channelValue(const KinematicsView& kin, double t, int k) const override;

 private:
  MarkerRef ref_;
  const Marker* m_ = nullptr;
};

}  // namespace odyn
