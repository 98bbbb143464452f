# The paper's Table 2 CVT powertrain up to the CVT secondary shaft (docs/powertrain.md):
# throttle, engine, clutch actuator, wet start clutch, TCU and variator, with the values of
# models/cvt_powertrain.yaml. Included by the coupled-vehicle models, which add the driver
# (an element named "driver") and the final drive to the multibody wheels in one of the two
# couplings.
powertrain:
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
