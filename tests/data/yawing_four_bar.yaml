# A four-bar in the vertical plane of a turntable driven through 286 deg of yaw (1 rad/s
# for 5 s). Its three redundant rows include a revolute's position row along the hinge
# axis, which lies along global x at the start and along y a quarter turn later: the rows
# kept must follow (tests/unit/test_integration_trust.cpp, RowsOfAMovingLoop).
odyn: 1
name: yawing_four_bar
gravity: [0, 0, -9.81]
ground:
  markers: [{name: O, point: [0, 0, 0]}]
bodies:
  - name: table
    mass: 10
    inertia: [1, 1, 2]
    position: [0, 0, 0]
    markers:
      - {name: axis, point: [0, 0, 0]}
      - {name: A, point: [0, -0.5, 1], z_axis: [1, 0, 0], x_axis: [0, 1, 0]}
      - {name: D, point: [0, 0.5, 1], z_axis: [1, 0, 0], x_axis: [0, 1, 0]}
  - name: crank
    mass: 1
    inertia: [0.02, 0.02, 0.002]
    position: [0, -0.5, 1.2]
    markers:
      - {name: a, point: [0, 0, -0.2], z_axis: [1, 0, 0], x_axis: [0, 1, 0]}
      - {name: b, point: [0, 0, 0.2], z_axis: [1, 0, 0], x_axis: [0, 1, 0]}
  - name: coupler
    mass: 2
    inertia: [0.2, 0.01, 0.2]
    position: [0, 0, 1.45]
    markers:
      - {name: b, point: [0, -0.5, -0.05], z_axis: [1, 0, 0], x_axis: [0, 1, 0]}
      - {name: c, point: [0, 0.5, 0.05], z_axis: [1, 0, 0], x_axis: [0, 1, 0]}
  - name: rocker
    mass: 1
    inertia: [0.03, 0.03, 0.002]
    position: [0, 0.5, 1.25]
    markers:
      - {name: c, point: [0, 0, 0.25], z_axis: [1, 0, 0], x_axis: [0, 1, 0]}
      - {name: d, point: [0, 0, -0.25], z_axis: [1, 0, 0], x_axis: [0, 1, 0]}
joints:
  - {name: turn, type: revolute, i: ground.O, j: table.axis}
  - {name: rA, type: revolute, i: table.A, j: crank.a}
  - {name: rB, type: revolute, i: crank.b, j: coupler.b}
  - {name: rC, type: revolute, i: coupler.c, j: rocker.c}
  - {name: rD, type: revolute, i: table.D, j: rocker.d}
drivers:
  - {name: yaw, type: rotation, i: ground.O, j: table.axis, function: {linear: [0, 1.0]}}
simulation: {integrator: pece, t_end: 5, output_interval: 0.01}
