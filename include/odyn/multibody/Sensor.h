#pragma once
// Sensor: an element that measures and acts on nothing. It reads the bodies' kinematics (and
// their accelerations, which result output supplies) and gives output channels; it has no
// states, loads or rows, so the assembly and the integrators never see it. Its own category
// keeps measurement out of the force list (a work meter or an energy balance sums forces).
#include <string>

#include "odyn/core/PObject.h"
#include "odyn/multibody/Force.h"  // KinematicsView

namespace odyn {

class Sensor : public PObject {
 public:
  using PObject::PObject;
  virtual int numChannels() const = 0;
  virtual std::string channelName(int k) const = 0;
  virtual std::string channelUnit(int k) const = 0;
  virtual double channelValue(const KinematicsView& kin, double t, int k) const = 0;
};

}  // namespace odyn
