# expect: urdf_malformed.yaml:3:5: urdf entry: .*malformed.urdf: malformed URDF: urdfdom could not parse the file
urdf:
  - {file: malformed.urdf}
