# expect: unknown_force_type.yaml:5:21: force 'f': unknown type 'magnet'
bodies:
  - {name: arm, mass: 1, inertia: [1, 1, 1]}
forces:
  - {name: f, type: magnet}
