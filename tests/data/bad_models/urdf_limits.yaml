# expect: urdf_limits.yaml:3:5: urdf entry: .*limits.urdf: joint 'elbow': joint limits: give the urdf entry 'limits: {stiffness: ..., damping: ...}' to model them as joint stops, or 'limits: ignore'
urdf:
  - {file: limits.urdf}
