# expect: inf_spring_actuator.yaml:12:82: spring_damper 's': 'actuator' linear must be finite numbers, got '.inf'
bodies:
  - name: arm
    mass: 1
    inertia: [1, 1, 1]
    markers:
      - {name: p, point: [0, 0, 0]}
ground:
  markers:
    - {name: O, point: [0, 0, 1]}
forces:
  - {name: s, type: spring_damper, i: ground.O, j: arm.p, actuator: {linear: [0, .inf]}, stiffness: 1}
