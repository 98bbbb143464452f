# expect: bad_marker_ref.yaml:7:38: spherical 'ball': 'i' must name a marker as body.marker, got 'armp'
bodies:
  - name: arm
    mass: 1
    inertia: [1, 1, 1]
joints:
  - {name: ball, type: spherical, i: armp, j: ground.O}
