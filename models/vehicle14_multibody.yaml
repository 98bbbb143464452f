# The 14-DOF car of the paper's Table 1, multibody part only (no tires): for the DOF analysis
# of vehicle.md section 1 (CTest vehicle14_dof: Gruebler 12, rank 52, 14 DOF, 2 redundant).
odyn: 1
name: vehicle14_multibody
gravity: [0, 0, -9.80665]
include:
  - {file: parts/vehicle14_chassis.yaml}
simulation:
  t_end: 1
  output_interval: 0.01
