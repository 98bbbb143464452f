#include "odyn/models/CvtPowertrain.h"

#include "odyn/powertrain/Clutch.h"
#include "odyn/powertrain/Cvt.h"
#include "odyn/powertrain/Driver.h"
#include "odyn/powertrain/Engine.h"

namespace odyn::models {

std::unique_ptr<Model> cvtPowertrain(const CvtPowertrainOptions& o) {
  auto model = std::make_unique<Model>();
  Model& m = *model;
  DriverParameters dp;
  dp.pedal = o.speedTarget ? nullptr : o.pedal;
  dp.brake = o.brake;
  dp.speedTarget = o.speedTarget;
  dp.vehicle = "vehicle";
  m.add<Driver>("driver", dp);
  m.add<ThrottleActuator>("throttle", ThrottleParameters{}, "driver", "engine");
  m.add<Engine>("engine", EngineParameters{}, "throttle");
  m.add<ClutchActuator>("clutch_actuator", ClutchActuatorParameters{}, "engine", "clutch");
  WetClutchParameters cp;
  cp.actuator = "clutch_actuator";
  m.add<WetClutch>("clutch", cp, "engine", "cvt", "", "primary");
  m.add<RatioController>("tcu", defaultRatioController(), "driver", "clutch", "cvt");
  VariatorParameters vp;
  vp.controller = "tcu";
  m.add<Variator>("cvt", vp);
  m.add<FinalDrive>("final_drive", "cvt", "secondary", "vehicle");
  m.add<LumpedVehicle>("vehicle", o.vehicle, "driver");
  m.finalize();
  return model;
}

}  // namespace odyn::models
