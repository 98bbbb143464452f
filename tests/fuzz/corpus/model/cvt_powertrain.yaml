# The paper's Table 2 CVT powertrain with its lumped vehicle (powertrain only):
# a wide-open-throttle launch from rest on a flat road. Parameters: docs/powertrain.md.
odyn: 1
name: cvt_powertrain
powertrain:
  - {name: driver, type: driver, pedal: 1.0}
  - {name: throttle, type: throttle, driver: driver, engine: engine, time_constant: 0.15}
  - {name: engine, type: engine, throttle: throttle, inertia: 0.0984, torque_time_constant: 0.1}
  - {name: clutch_actuator, type: clutch_actuator, engine: engine, clutch: clutch, time_constant: 0.2, max_pressure: 8.0e5}
  - name: clutch
    type: wet_clutch
    input: engine
    output: cvt
    output_port: primary
    actuator: clutch_actuator
    mu: 0.073
    faces: 6
    outer_radius: 0.0838
    inner_radius: 0.06345
  - {name: tcu, type: ratio_controller, driver: driver, clutch: clutch, variator: cvt, min_ratio: 0.442, max_ratio: 2.455}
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
