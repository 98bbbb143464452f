# IFToMM A01 simple pendulum: 1 kg point mass on a massless 1 m link, released from rest at
# x = +1 m under g = 9.81 m/s^2 along -y. Closed-form reference: docs/references.md (A01).
odyn: 1
name: simple_pendulum
gravity: [0, -9.81, 0]
ground:
  markers:
    - {name: O, point: [0, 0, 0]}
bodies:
  - name: bob
    mass: 1.0
    inertia: [1.0e-3, 1.0e-3, 1.0e-3]   # nominal; a point mass carries no moment
    position: [1, 0, 0]
    markers:
      - {name: c, point: [0, 0, 0]}
joints:
  - {name: link, type: distance, i: ground.O, j: bob.c, length: 1.0}
simulation:
  integrator: pece
  t_end: 10
  output_interval: 0.01
  rtol: 1.0e-10
  atol: 1.0e-10
