# expect: vector_length.yaml:6:15: body 'arm': 'position' must have 3 components, got 2
bodies:
  - name: arm
    mass: 1
    inertia: [1, 1, 1]
    position: [1, 2]
