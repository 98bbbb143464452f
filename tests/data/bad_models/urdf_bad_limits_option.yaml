# expect: urdf_bad_limits_option.yaml:3:33: urdf entry: 'limits' must be reject or ignore
urdf:
  - {file: limits.urdf, limits: clamp}
