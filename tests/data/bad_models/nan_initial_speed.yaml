# expect: nan_initial_speed.yaml:3:76: shaft 'w': 'initial_speed' must be a finite number, got '.nan'
powertrain:
  - {name: w, type: shaft, inertia: 1.0, viscous_loss: 0.1, initial_speed: .nan}
