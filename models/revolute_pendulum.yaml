# ADAMS/Chrono Revolute_Case01: 1 kg pendulum, CoM 2 m from a revolute about global y,
# centroidal inertia (0.04, 0.1, 0.1), gravity 9.80665 along -z, released from rest.
odyn: 1
name: revolute_pendulum
gravity: [0, 0, -9.80665]
ground:
  markers:
    - {name: pivot, point: [0, 0, 0], z_axis: [0, 1, 0], x_axis: [0, 0, 1]}
bodies:
  - name: pendulum
    mass: 1.0
    inertia: [0.04, 0.1, 0.1]
    position: [2, 0, 0]
    markers:
      - {name: pivot, point: [-2, 0, 0], z_axis: [0, 1, 0], x_axis: [0, 0, 1]}
joints:
  - {name: rev, type: revolute, i: pendulum.pivot, j: ground.pivot}
simulation:
  t_end: 5
  output_interval: 0.01
  rtol: 1.0e-10
  atol: 1.0e-10
