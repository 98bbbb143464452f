# expect: urdf_missing_file.yaml:3:5: urdf entry: .*no_such_arm.urdf: URDF file does not exist
urdf:
  - {file: no_such_arm.urdf}
