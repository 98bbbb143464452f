# expect: zero_force_direction.yaml:9:5: point_force 'f': direction must not be zero
bodies:
  - name: arm
    mass: 1
    inertia: [1, 1, 1]
    markers:
      - {name: p, point: [0, 0, 0]}
forces:
  - {name: f, type: point_force, marker: arm.p, direction: [0, 0, 0], magnitude: 1}
