# expect: duplicate_key.yaml:6:5: body 'arm': duplicate key 'mass'
bodies:
  - name: arm
    mass: 1
    inertia: [1, 1, 1]
    mass: 2
