# The 14-DOF car of the paper's Table 1 on its Magic Formula tires, on a flat road.
odyn: 1
name: vehicle14
gravity: [0, 0, -9.80665]
include:
  - {file: parts/vehicle14_chassis.yaml}
  - {file: parts/vehicle14_tires.yaml}
simulation:
  t_end: 2
  output_interval: 0.01
  rtol: 1.0e-8
  atol: 1.0e-8
