# expect: nan_marker_point.yaml:7:27: body 'arm' marker: 'point' must be finite numbers, got '.nan'
bodies:
  - name: arm
    mass: 1
    inertia: [1, 1, 1]
    markers:
      - {name: p, point: [.nan, 0, 0]}
