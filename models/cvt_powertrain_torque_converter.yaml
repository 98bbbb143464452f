# The Table 2 CVT powertrain with a torque converter in place of the wet start clutch (and its
# actuator): a wide-open-throttle launch from rest. The converter's tables are illustrative
# (odyn info --schema torque_converter); its lock-up clutch engages from t = 6 s.
odyn: 1
name: cvt_powertrain_torque_converter
powertrain:
  - {name: driver, type: driver, pedal: 1.0}
  - {name: throttle, type: throttle, driver: driver, engine: engine, time_constant: 0.15}
  - {name: engine, type: engine, throttle: throttle, inertia: 0.0984, torque_time_constant: 0.1}
  - name: converter
    type: torque_converter
    input: engine
    output: cvt
    output_port: primary
    capacity_factor: {speed_ratio: [0, 0.2, 0.4, 0.6, 0.8, 0.87, 0.95], value: [135, 136, 138, 142, 160, 185, 260]}
    torque_ratio: {speed_ratio: [0, 0.2, 0.4, 0.6, 0.8, 0.87, 0.95], value: [2.1, 1.85, 1.6, 1.35, 1.1, 1.0, 1.0]}
    lockup: {step: [6.0, 0.0, 6.5, 400.0]}
  - {name: tcu, type: ratio_controller, driver: driver, clutch: converter, variator: cvt, min_ratio: 0.442, max_ratio: 2.455}
  - {name: cvt, type: cvt_variator, controller: tcu, time_constant: 0.8, efficiency: 0.90, min_ratio: 0.442, max_ratio: 2.455}
  - {name: final_drive, type: final_drive, input: cvt, input_port: secondary, wheels: vehicle, ratio: 3.611, efficiency: 0.97}
  - {name: vehicle, type: lumped_vehicle, driver: driver, mass: 1310.84, drag_coefficient: 0.36, frontal_area: 1.8,
     rolling_resistance: 0.01144053, tire_radius: 0.286, wheel_inertia: 0.91, road_mu: 0.85}
simulation:
  integrator: pece
  t_end: 20
  output_interval: 0.01
  rtol: 1.0e-9
  atol: 1.0e-9
