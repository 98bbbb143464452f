# A translation driver along a revolute's own axis: the driver's row is the revolute's axial
# row again, one of them is dropped as redundant, and the driver then cannot be followed
# (issue 18: it was violated by 1 m with exit 0). The run stops naming the equation.
odyn: 1
name: driver_along_revolute_axis
gravity: [0, -9.81, 0]
ground:
  markers:
    - {name: O, point: [0, 0, 0]}
bodies:
  - name: arm
    mass: 1.0
    inertia: [0.01, 0.1, 0.1]
    position: [0.5, 0, 0]
    markers:
      - {name: p, point: [-0.5, 0, 0]}
joints:
  - {name: hinge, type: revolute, i: ground.O, j: arm.p}
drivers:
  - {name: lift, type: translation, i: ground.O, j: arm.p, function: {linear: [0, 1.0]}}
simulation:
  t_end: 1
  output_interval: 0.01
