# expect: shape_unknown_type.yaml:8:16: body 'arm' shape 1: unknown shape type 'cone' \(box, cylinder, sphere, link, mesh\)
bodies:
  - name: arm
    mass: 1
    inertia: [1, 1, 1]
    markers: [{name: o}]
    shapes:
      - {type: cone, radius: 0.1}
