# expect: missing_marker.yaml:8:5: spherical 'ball': refers to marker 'arm.q', but body 'arm' has no marker 'q'
bodies:
  - name: arm
    mass: 1
    inertia: [1, 1, 1]
    markers: [{name: p}]
joints:
  - name: ball
    type: spherical
    i: arm.q
    j: ground.O
ground:
  markers: [{name: O}]
