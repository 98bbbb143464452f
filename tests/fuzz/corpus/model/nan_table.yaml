# expect: nan_table.yaml:12:114: spring_damper 's': 'actuator' table value must be finite numbers, got '.nan'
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
  - {name: s, type: spring_damper, i: ground.O, j: arm.p, stiffness: 1, actuator: {table: {t: [0, 1], value: [0, .nan]}}}
