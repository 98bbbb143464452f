# The coupled vehicle of the paper's section 4, monolithic coupling (b): the Table 1 car on
# its Magic Formula tires with the Table 2 CVT powertrain, the final drive tied to the front
# wheels' spin relative to their spindles (reaction on the chassis: inboard half-shafts), all
# in one DAE (eq. 9). Steering is held straight by steer-angle drivers. WOT launch from rest.
odyn: 1
name: vehicle14_cvt
gravity: [0, 0, -9.80665]
include:
  - {file: parts/vehicle14_chassis.yaml}
drivers:
  - {name: steer_l, type: rotation, i: lca_l.lbj, j: spindle_l.kingpin, function: 0}
  - {name: steer_r, type: rotation, i: lca_r.lbj, j: spindle_r.kingpin, function: 0}
forces:
  - {name: tire_fl, type: tire, hub: fl_wheel.hub}
  - {name: tire_fr, type: tire, hub: fr_wheel.hub}
  - {name: tire_rl, type: tire, hub: rl_wheel.hub}
  - {name: tire_rr, type: tire, hub: rr_wheel.hub}
powertrain:
  - {name: driver, type: driver, pedal: 1.0}
  - {name: throttle, type: throttle, driver: driver, engine: engine}
  - {name: engine, type: engine, throttle: throttle}
  - {name: clutch_actuator, type: clutch_actuator, engine: engine, clutch: clutch}
  - {name: clutch, type: wet_clutch, input: engine, output: cvt, output_port: primary, actuator: clutch_actuator}
  - {name: tcu, type: ratio_controller, driver: driver, clutch: clutch, variator: cvt}
  - {name: cvt, type: cvt_variator, controller: tcu}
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
simulation:
  integrator: ida
  t_end: 5
  output_interval: 0.01
  rtol: 1.0e-6
  atol: 1.0e-6
