# The coupled vehicle of the paper's section 4 with the monolithic coupling (b): the Table 1
# car on its Magic Formula tires with the Table 2 CVT powertrain, in one DAE (eq. 9). The final
# drive is a kinematic tie between the CVT secondary and the mean spin of the front wheels
# relative to their spindles; the drive reaction goes on the chassis (inboard half-shafts of a
# transaxle). Steering is held straight by steer-angle drivers. Wide-open-throttle launch from
# rest on a flat road, after the car has settled on its tires.
odyn: 1
name: vehicle14_cvt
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
  t_end: 20
  output_interval: 0.01
  rtol: 1.0e-6
  atol: 1.0e-6
