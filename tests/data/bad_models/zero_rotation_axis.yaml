# expect: zero_rotation_axis.yaml:6:25: body 'arm': orientation axis must not be zero
bodies:
  - name: arm
    mass: 1
    inertia: [1, 1, 1]
    orientation: {axis: [0, 0, 0], angle: 0.5}
