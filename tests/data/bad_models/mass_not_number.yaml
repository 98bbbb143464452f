# expect: mass_not_number.yaml:4:11: body 'arm': 'mass' must be a number, got 'heavy'
bodies:
  - name: arm
    mass: heavy
    inertia: [1, 1, 1]
