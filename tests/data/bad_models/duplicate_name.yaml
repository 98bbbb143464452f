# expect: duplicate_name.yaml:4:11: bodies: duplicate element name 'arm'
bodies:
  - {name: arm, mass: 1, inertia: [1, 1, 1]}
  - name: arm
    mass: 2
    inertia: [1, 1, 1]
