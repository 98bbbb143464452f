# expect: missing_body.yaml:8:5: revolute 'hinge': refers to body 'chassis', which does not exist
bodies:
  - name: arm
    mass: 1
    inertia: [1, 1, 1]
    markers: [{name: p}]
joints:
  - name: hinge
    type: revolute
    i: arm.p
    j: chassis.p
