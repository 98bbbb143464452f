# expect: negative_length.yaml:7:5: distance 'rod': length must be positive
ground:
  markers: [{name: O}]
bodies:
  - {name: arm, mass: 1, inertia: [1, 1, 1], markers: [{name: p}]}
joints:
  - {name: rod, type: distance, i: arm.p, j: ground.O, length: -1}
