# expect: unknown_joint_type.yaml:7:22: joint 'j1': unknown type 'hinge'
bodies:
  - name: arm
    mass: 1
    inertia: [1, 1, 1]
joints:
  - {name: j1, type: hinge, i: arm.p, j: ground.O}
