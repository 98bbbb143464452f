# expect: duplicate_marker.yaml:8:9: body 'arm': duplicate marker 'p'
bodies:
  - name: arm
    mass: 1
    inertia: [1, 1, 1]
    markers:
      - {name: p}
      - {name: p, point: [1, 0, 0]}
