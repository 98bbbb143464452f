# Step steer at 80 km/h (issue 5): the Table 1 car on its tires, rolling at 22.22 m/s after
# settling, steers both front wheels by 0.8 deg about their kingpins (smooth step from 0.5 to
# 0.7 s; the road-wheel angle is 0.99 of it, the kingpin being tilted 8 deg). A drive torque of
# 55.5 N m per front wheel balances the straight-line drag and rolling resistance
# (186 + 161 N at 80 km/h), so the speed stays near 80 km/h; it ramps in over 0.05 s after the
# static settle (at rest it would only spin the wheels). Steady lateral acceleration
# about 0.22 g: the linear range, compared with the linear bicycle model by the unit tests
# StepSteer.* (tests/unit/test_vehicle_maneuvers.cpp).
odyn: 1
name: vehicle14_step_steer
gravity: [0, 0, -9.80665]
include:
  - {file: parts/vehicle14_chassis.yaml}
  - {file: parts/vehicle14_tires.yaml}
drivers:
  - {name: steer_l, type: rotation, i: lca_l.lbj, j: spindle_l.kingpin, function: {step: [0.5, 0, 0.7, 0.013962634]}}
  - {name: steer_r, type: rotation, i: lca_r.lbj, j: spindle_r.kingpin, function: {step: [0.5, 0, 0.7, 0.013962634]}}
forces:
  - {name: drive_l, type: joint_torque, i: spindle_l.hub, j: fl_wheel.hub, torque: {step: [0, 0, 0.05, 55.5]}}
  - {name: drive_r, type: joint_torque, i: spindle_r.hub, j: fr_wheel.hub, torque: {step: [0, 0, 0.05, 55.5]}}
simulation:
  integrator: pece
  settle: true
  initial_speed: 22.2222222
  t_end: 4
  output_interval: 0.005
  rtol: 1.0e-6
  atol: 1.0e-6
# ISO 7401 metrics of the yaw rate and the lateral acceleration against the steer (the
# kingpin angle of the left front wheel), written to the summary and
# vehicle14_step_steer_metrics.csv (docs/vehicle.md, "Maneuver metrics").
metrics:
  - {name: yaw_rate, type: step_response, input: steer_l.target, output: vehicle.yaw_rate, steady_window: 1.0}
  - {name: lateral_acceleration, type: step_response, input: steer_l.target, output: vehicle.ay, steady_window: 1.0}
