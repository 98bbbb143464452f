# expect: map_axis.yaml:6:17: engine 'engine': torque_map: first axis is not strictly increasing at point 3
powertrain:
  - name: engine
    type: engine
    throttle: throttle
    torque_map: {throttle: [0, 0.5, 0.4], speed_rpm: [1000, 2000], torque: [[1, 2], [3, 4], [5, 6]]}
