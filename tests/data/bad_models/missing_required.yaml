# expect: missing_required.yaml:7:5: distance 'rod': missing required key 'length'
bodies:
  - name: arm
    mass: 1
    inertia: [1, 1, 1]
joints:
  - name: rod
    type: distance
    i: arm.p
    j: ground.O
