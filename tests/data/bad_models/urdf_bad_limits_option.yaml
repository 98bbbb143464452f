# expect: urdf_bad_limits_option.yaml:3:33: urdf entry: 'limits' must be reject, ignore or {stiffness: ..., damping: ..., onset: ...}
urdf:
  - {file: limits.urdf, limits: clamp}
