# expect: shape_link_same_point.yaml:8:9: body 'arm' shape 1: the link's markers are at the same point
bodies:
  - name: arm
    mass: 1
    inertia: [1, 1, 1]
    markers: [{name: a}, {name: b}]
    shapes:
      - type: link
        from: a
        to: b
        radius: 0.01
