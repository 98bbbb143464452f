# expect: table_bad_interpolation.yaml:8:114: rotation driver 'd': 'function' table: interpolation must be spline, linear or monotone, got 'monotonic'; did you mean 'monotone'\?
bodies:
  - name: arm
    mass: 1
    inertia: [1, 1, 1]
    markers: [{name: p}]
drivers:
  - {name: d, type: rotation, i: ground.O, j: arm.p, function: {table: {t: [0, 1], value: [0, 1], interpolation: monotonic}}}
ground:
  markers: [{name: O}]
