# expect: missing_engine.yaml:4:5: throttle 'throttle': refers to engine 'motor', which does not exist
powertrain:
  - {name: driver, type: driver, pedal: 1}
  - {name: throttle, type: throttle, driver: driver, engine: motor}
