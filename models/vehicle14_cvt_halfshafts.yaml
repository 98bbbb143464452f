# The coupled vehicle with the paper's force coupling (a): the Table 2 CVT drives a
# differential output shaft through the final drive, and compliant half-shafts apply their
# torques to the front wheels (reaction on the chassis) while reading the wheels' spin relative
# to their spindles. Otherwise as models/vehicle14_cvt.yaml (coupling b).
# Half-shaft data [assumed, docs/vehicle.md]: 8 kN m/rad and 20 N m s/rad per side; the
# differential carrier and inner half-shaft parts 0.05 kg m^2.
odyn: 1
name: vehicle14_cvt_halfshafts
gravity: [0, 0, -9.80665]
include:
  - {file: parts/vehicle14_chassis.yaml}
  - {file: parts/vehicle14_tires.yaml}
  - {file: parts/cvt_transaxle.yaml}
drivers:
  - {name: steer_l, type: rotation, i: lca_l.lbj, j: spindle_l.kingpin, function: 0}
  - {name: steer_r, type: rotation, i: lca_r.lbj, j: spindle_r.kingpin, function: 0}
powertrain:
  - {name: driver, type: driver, pedal: 1.0}   # wide open throttle
  - {name: differential, type: shaft, inertia: 0.05}
  - {name: final_drive, type: final_drive, input: cvt, input_port: secondary, wheels: differential, ratio: 3.611, efficiency: 0.97}
  - name: half_shafts
    type: half_shafts
    input: differential
    stiffness: 8000
    damping: 20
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
  t_end: 20
  output_interval: 0.01
  rtol: 1.0e-6
  atol: 1.0e-6
