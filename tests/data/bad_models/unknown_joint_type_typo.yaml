# expect: unknown_joint_type_typo.yaml:7:22: joint 'j1': unknown type 'revolut'; did you mean 'revolute'\?
bodies:
  - name: arm
    mass: 1
    inertia: [1, 1, 1]
joints:
  - {name: j1, type: revolut, i: ground.o, j: arm.o, axis: [0, 0, 1]}
