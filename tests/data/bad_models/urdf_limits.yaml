# expect: urdf_limits.yaml:3:5: urdf entry: .*limits.urdf: joint 'elbow': joint limits are not modelled by odyn; set 'limits: ignore'
urdf:
  - {file: limits.urdf}
