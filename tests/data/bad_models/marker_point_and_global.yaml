# expect: marker_point_and_global.yaml:7:9: body 'arm' marker: give 'point' or 'point_global', not both
bodies:
  - name: arm
    mass: 1
    inertia: [1, 1, 1]
    markers:
      - {name: p, point: [0, 0, 0], point_global: [1, 0, 0]}
