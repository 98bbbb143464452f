# Ramp steer at 50 km/h from the handwheel (issue 5): the driver's handwheel angle (deg)
# ramps from 0 to 90 deg between 1 and 5 s, and each front wheel's steer angle about its
# kingpin (rad) follows vehicle.md section 5's table of the rack-and-tie-rod geometry (left
# wheel; the right one is delta_R(d) = -delta_L(-d)), so the inner and outer wheels differ as
# the linkage dictates (88 % Ackermann). No drive: the car coasts.
odyn: 1
name: vehicle14_ramp_steer
gravity: [0, 0, -9.80665]
include:
  - {file: parts/vehicle14_chassis.yaml}
  - {file: parts/vehicle14_tires.yaml}
drivers:
  - name: steer_l
    type: rotation
    i: lca_l.lbj
    j: spindle_l.kingpin
    function:
      lookup:
        input: &handwheel {step: [1.0, 0, 5.0, 90]}
        x: &handwheel_deg [-450, -386, -257, -129, 0, 129, 257, 386, 450]
        y: [-0.482933, -0.413468, -0.276111, -0.139277, 0.0, 0.145735, 0.30456, 0.491659, 0.60912]
  - name: steer_r
    type: rotation
    i: lca_r.lbj
    j: spindle_r.kingpin
    function:
      lookup:
        input: *handwheel
        x: *handwheel_deg
        y: [-0.60912, -0.491659, -0.30456, -0.145735, -0.0, 0.139277, 0.276111, 0.413468, 0.482933]
simulation:
  integrator: pece
  settle: true
  initial_speed: 13.8888889
  t_end: 6
  output_interval: 0.01
  rtol: 1.0e-6
  atol: 1.0e-6
