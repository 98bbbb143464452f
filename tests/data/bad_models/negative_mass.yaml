# expect: negative_mass.yaml:3:5: body 'arm': mass must be positive and finite, got -2 kg
bodies:
  - name: arm
    mass: -2
    inertia: [1, 1, 1]
