# expect: inertia_not_spd.yaml:3:5: body 'arm': inertia tensor is not positive definite
bodies:
  - name: arm
    mass: 1
    inertia: [1, 1, -1]
