# expect: actuator_not_read.yaml:8:5: clutch_actuator .actuator.: clutch .clutch. does not take its pressure from this actuator \(give it actuator: actuator\)
powertrain:
  - {name: driver, type: driver, pedal: 1}
  - {name: throttle, type: throttle, driver: driver, engine: engine}
  - {name: engine, type: engine, throttle: throttle}
  - {name: out, type: shaft, inertia: 0.5}
  - {name: clutch, type: wet_clutch, input: engine, output: out, pressure: 2.0e5}
  - {name: actuator, type: clutch_actuator, engine: engine, clutch: clutch}
