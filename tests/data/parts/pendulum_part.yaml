# A part: an arm on a hinge about x, hanging off the side; its placement comes from the
# including file. Ground markers and elements get the include's prefix.
ground:
  markers:
    - {name: pivot, point: [0, 0.5, 1.0], z_axis: [1, 0, 0], x_axis: [0, 1, 0]}
bodies:
  - name: arm
    mass: 1.5
    inertia: [0.05, 0.02, 0.04, 0.003, 0.001, 0.002]
    position: [0.1, 0.8, 0.6]
    orientation: {axis: [1, 0.2, 0], angle: 0.4}
    markers:
      - {name: pivot, point_global: [0, 0.5, 1.0], z_axis: [1, 0, 0], x_axis: [0, 1, 0]}
joints:
  - {name: hinge, type: revolute, i: ground.pivot, j: arm.pivot}
forces:
  - {name: damper, type: rotational_spring_damper, i: ground.pivot, j: arm.pivot, stiffness: 2.0, damping: 0.05}
