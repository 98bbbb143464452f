# Straight-line braking from 80 km/h (issue 5): after the static settle the car rolls at
# 22.22 m/s; brake torques rise from 0.3 to 0.5 s to 900 N m per front wheel and 350 N m per
# rear wheel (72/28 split, about 0.55 g, below the tires' friction limit) and hold until the
# car stops. The brakes act on the wheel joints (spindle-wheel in front, chassis-wheel at the
# rear); the deceleration is checked against the closed form in test_vehicle_maneuvers.
odyn: 1
name: vehicle14_braking
gravity: [0, 0, -9.80665]
include:
  - {file: parts/vehicle14_chassis.yaml}
  - {file: parts/vehicle14_tires.yaml}
drivers:
  - {name: steer_l, type: rotation, i: lca_l.lbj, j: spindle_l.kingpin, function: 0}
  - {name: steer_r, type: rotation, i: lca_r.lbj, j: spindle_r.kingpin, function: 0}
forces:
  - {name: brake_fl, type: brake, i: spindle_l.hub, j: fl_wheel.hub, torque: {step: [0.3, 0, 0.5, 900]}}
  - {name: brake_fr, type: brake, i: spindle_r.hub, j: fr_wheel.hub, torque: {step: [0.3, 0, 0.5, 900]}}
  - {name: brake_rl, type: brake, i: chassis.rear_l, j: rl_wheel.hub, torque: {step: [0.3, 0, 0.5, 350]}}
  - {name: brake_rr, type: brake, i: chassis.rear_r, j: rr_wheel.hub, torque: {step: [0.3, 0, 0.5, 350]}}
simulation:
  integrator: pece
  settle: true
  initial_speed: 22.2222222
  t_end: 5
  output_interval: 0.01
  rtol: 1.0e-6
  atol: 1.0e-6
