# A bob held by two distance constraints of 1 m to points 2 m apart: it is locked at the
# midpoint, but the two rows are parallel there, so one is dropped as redundant. The bob
# must not then swing as a pendulum on the other one (issue 18: it did, violating the
# dropped row by 7.95 m with exit 0): the run stops naming the dropped equation.
odyn: 1
name: locked_by_redundant_rows
gravity: [0, -9.81, 0]
ground:
  markers:
    - {name: A, point: [-1, 0, 0]}
    - {name: B, point: [1, 0, 0]}
bodies:
  - name: bob
    mass: 1.0
    inertia: [0.01, 0.01, 0.01]
    position: [0, 0, 0]
    markers:
      - {name: c, point: [0, 0, 0]}
joints:
  - {name: link_a, type: distance, i: ground.A, j: bob.c, length: 1.0}
  - {name: link_b, type: distance, i: ground.B, j: bob.c, length: 1.0}
simulation:
  t_end: 1
  output_interval: 0.01
