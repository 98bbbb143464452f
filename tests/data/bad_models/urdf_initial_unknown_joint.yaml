# expect: urdf_initial_unknown_joint.yaml:3:5: urdf entry: .*arm6.urdf: initial position of 'j9': the URDF has no joint of that name
urdf:
  - {file: ../../../models/arm6.urdf, initial: {j1: 0.2, j9: 0.1}}
