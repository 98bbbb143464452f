# expect: urdf_massless_link.yaml:3:5: urdf entry: .*massless.urdf: link 'l1' has no inertial \(mass\)
urdf:
  - {file: massless.urdf}
