# The 14-DOF car of the paper's Table 1 on its Magic Formula tires, on a flat road.
odyn: 1
name: vehicle14
gravity: [0, 0, -9.80665]
include:
  - {file: parts/vehicle14_chassis.yaml}
forces:
  # 205/60R15 Magic Formula tires (vehicle.md section 4): R0 0.3414 m, kz 200 kN/m, cz 300 N s/m.
  - {name: tire_fl, type: tire, hub: fl_wheel.hub}
  - {name: tire_fr, type: tire, side: right, hub: fr_wheel.hub}
  - {name: tire_rl, type: tire, hub: rl_wheel.hub}
  - {name: tire_rr, type: tire, side: right, hub: rr_wheel.hub}
simulation:
  t_end: 2
  output_interval: 0.01
  rtol: 1.0e-8
  atol: 1.0e-8
