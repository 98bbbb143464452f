# expect: not_a_shaft.yaml:5:5: wet_clutch 'clutch': 'driver' is a driver, which has no shaft to connect to
powertrain:
  - {name: driver, type: driver, pedal: 1}
  - {name: b, type: shaft, inertia: 0.1}
  - {name: clutch, type: wet_clutch, input: driver, output: b, pressure: 1.0e5}
