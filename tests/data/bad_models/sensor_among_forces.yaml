# expect: sensor_among_forces.yaml:6:27: force 'vehicle': 'vehicle_sensor' is a sensor: list it under 'sensors'
bodies:
  - {name: chassis, mass: 1000, inertia: [400, 1600, 1800], position: [0, 0, 0.5],
     markers: [{name: cg, point: [0, 0, 0]}]}
forces:
  - {name: vehicle, type: vehicle_sensor, marker: chassis.cg}
