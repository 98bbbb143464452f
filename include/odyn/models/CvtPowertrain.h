#pragma once
// The CVT powertrain of the paper's Table 2 and Fig. 4 (powertrain.md), alone with its
// lumped vehicle: the paper's powertrain-only path.
#include <memory>

#include "odyn/math/TimeFunction.h"
#include "odyn/powertrain/LumpedVehicle.h"
#include "odyn/system/Model.h"

namespace odyn::models {

struct CvtPowertrainOptions {
  TimeFunctionPtr pedal = constant(1.0);  ///< wide open throttle from t = 0
  TimeFunctionPtr brake;                  ///< none
  /// When set, the driver follows this speed (m/s) with its PI controller instead of a pedal.
  TimeFunctionPtr speedTarget;
  LumpedVehicleParameters vehicle;        ///< Table 2 defaults
};

/// Elements: driver, throttle, engine, clutch_actuator, clutch, tcu, cvt, final_drive, vehicle.
std::unique_ptr<Model> cvtPowertrain(const CvtPowertrainOptions& options = {});

}  // namespace odyn::models
