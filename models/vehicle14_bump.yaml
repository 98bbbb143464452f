# A single bump at 50 km/h (issue 5): the Table 1 car rolling at 13.89 m/s over a 30 mm high,
# 0.5 m long (1 - cos) bump across the road at x = 3 m. The front wheels hit it at 0.22 s,
# the rears at 0.40 s. The front wheel hop (12.8 Hz undamped, vehicle.md section 6) shows in
# the front tire deflection after the bump; the body responses stay bounded.
odyn: 1
name: vehicle14_bump
gravity: [0, 0, -9.80665]
include:
  - {file: parts/vehicle14_chassis.yaml}
drivers:
  - {name: steer_l, type: rotation, i: lca_l.lbj, j: spindle_l.kingpin, function: 0}
  - {name: steer_r, type: rotation, i: lca_r.lbj, j: spindle_r.kingpin, function: 0}
forces:
  - {name: tire_fl, type: tire, hub: fl_wheel.hub, tir: tires/pacejka2006_205_60R15.tir, free_radius: 0.3414, road_mu: 0.85,
     road_profile: {bump: [3.0, 0.5, 0.03]}}
  - {name: tire_fr, type: tire, side: right, hub: fr_wheel.hub, tir: tires/pacejka2006_205_60R15.tir, free_radius: 0.3414, road_mu: 0.85,
     road_profile: {bump: [3.0, 0.5, 0.03]}}
  - {name: tire_rl, type: tire, hub: rl_wheel.hub, tir: tires/pacejka2006_205_60R15.tir, free_radius: 0.3414, road_mu: 0.85,
     road_profile: {bump: [3.0, 0.5, 0.03]}}
  - {name: tire_rr, type: tire, side: right, hub: rr_wheel.hub, tir: tires/pacejka2006_205_60R15.tir, free_radius: 0.3414, road_mu: 0.85,
     road_profile: {bump: [3.0, 0.5, 0.03]}}
simulation:
  integrator: pece
  settle: true
  initial_speed: 13.8888889
  t_end: 1.5
  output_interval: 0.002
  rtol: 1.0e-7
  atol: 1.0e-7
