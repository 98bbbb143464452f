# expect: negative_stiffness.yaml:7:5: spring_damper 'coil': stiffness must be >= 0 N/m
ground:
  markers: [{name: O}]
bodies:
  - {name: arm, mass: 1, inertia: [1, 1, 1], markers: [{name: p}]}
forces:
  - {name: coil, type: spring_damper, i: ground.O, j: arm.p, stiffness: -5}
