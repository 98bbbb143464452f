# The car of models/vehicle14.yaml with the directions that have no stiffness at standstill
# locked for the static equilibrium: chassis x, y and yaw, the two steer rotations and the four
# wheel spins (9 locks; heave, pitch, roll and the two front bounces stay free). None of the
# locks can carry a vertical load, so the tire loads must add up to the weight.
odyn: 1
name: vehicle14_static
gravity: [0, 0, -9.80665]
include:
  - {file: ../../models/parts/vehicle14_chassis.yaml}
  - {file: ../../models/parts/vehicle14_tires.yaml}
ground:
  markers:
    - {name: cg_line, point: [-1.0186, 0, 0.550], z_axis: [0, 0, 1], x_axis: [1, 0, 0]}
external_markers:
  - {body: chassis, marker: {name: cg, point_global: [-1.0186, 0, 0.550], z_axis: [0, 0, 1], x_axis: [1, 0, 0]}}
joints:
  - {name: lock_xy, type: point_on_line, i: ground.cg_line, j: chassis.cg}
drivers:
  - {name: lock_yaw, type: rotation, i: ground.cg_line, j: chassis.cg, function: 0}
  - {name: lock_steer_l, type: rotation, i: lca_l.lbj, j: spindle_l.kingpin, function: 0}
  - {name: lock_steer_r, type: rotation, i: lca_r.lbj, j: spindle_r.kingpin, function: 0}
  - {name: lock_spin_fl, type: rotation, i: spindle_l.hub, j: fl_wheel.hub, function: 0}
  - {name: lock_spin_fr, type: rotation, i: spindle_r.hub, j: fr_wheel.hub, function: 0}
  - {name: lock_spin_rl, type: rotation, i: chassis.rear_l, j: rl_wheel.hub, function: 0}
  - {name: lock_spin_rr, type: rotation, i: chassis.rear_r, j: rr_wheel.hub, function: 0}
