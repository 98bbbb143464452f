# Speed following with the driver model on the coupled car (issue 5): the PI driver of
# docs/powertrain.md reads the chassis speed and follows a smooth step from rest at 2 s to 80 km/h
# at 12 s, then holds it; otherwise models/vehicle14_cvt.yaml (coupling b).
odyn: 1
name: vehicle14_cvt_speed_follow
gravity: [0, 0, -9.80665]
include:
  - {file: parts/vehicle14_chassis.yaml}
  - {file: parts/vehicle14_tires.yaml}
  - {file: parts/cvt_transaxle.yaml}
drivers:
  - {name: steer_l, type: rotation, i: lca_l.lbj, j: spindle_l.kingpin, function: 0}
  - {name: steer_r, type: rotation, i: lca_r.lbj, j: spindle_r.kingpin, function: 0}
powertrain:
  - {name: driver, type: driver, vehicle: chassis.sensor, kp: 0.15, ki: 0.03, speed_target: {step: [2, 0, 12, 22.2222]}}
  - name: final_drive
    type: wheel_final_drive
    input: cvt
    input_port: secondary
    ratio: 3.611
    efficiency: 0.97
    left_hub: fl_wheel.hub
    left_carrier: spindle_l.hub
    left_reaction: chassis
    right_hub: fr_wheel.hub
    right_carrier: spindle_r.hub
    right_reaction: chassis
  # Work of every force element on the bodies (J): the energy balance of the coupled car.
  - {name: energy, type: work_meter}
simulation:
  integrator: pece
  settle: true
  t_end: 30
  output_interval: 0.01
  rtol: 1.0e-6
  atol: 1.0e-6
