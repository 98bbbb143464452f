# expect: negative_inertia.yaml:3:5: shaft 'flywheel': inertia must be positive
powertrain:
  - {name: flywheel, type: shaft, inertia: -0.1}
