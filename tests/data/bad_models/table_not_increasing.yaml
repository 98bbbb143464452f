# expect: table_not_increasing.yaml:11:23: rotation driver 'drive': 'function': table abscissae must increase strictly
ground:
  markers: [{name: O}]
bodies:
  - {name: arm, mass: 1, inertia: [1, 1, 1], markers: [{name: p}]}
drivers:
  - name: drive
    type: rotation
    i: ground.O
    j: arm.p
    function: {table: {t: [0, 1, 0.5], value: [0, 1, 2]}}
