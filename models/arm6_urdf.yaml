# The six-joint arm of arm6.urdf imported through urdfdom and fixed to the ground.
odyn: 1
name: arm6_urdf
gravity: [0, 0, -9.81]
urdf:
  - {file: arm6.urdf}
simulation:
  t_end: 0.5
  output_interval: 0.01
  rtol: 1.0e-12
  atol: 1.0e-12
