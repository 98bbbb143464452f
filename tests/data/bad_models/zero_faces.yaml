# expect: zero_faces.yaml:5:5: wet_clutch 'clutch': number of friction faces must be positive, got 0
powertrain:
  - {name: a, type: shaft, inertia: 0.1}
  - {name: b, type: shaft, inertia: 0.1}
  - {name: clutch, type: wet_clutch, input: a, output: b, faces: 0, pressure: 1.0e5}
