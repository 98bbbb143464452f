# Andrews' squeezing mechanism (Hairer & Wanner; Mazzia & Magherini test set) in absolute
# coordinates: 7 planar bodies, 10 revolutes about z, the spring C-D and the driving torque.
# Written by tools/make_andrews_model.py from the published parameters and q(0).
odyn: 1
name: andrews
ground:
  markers:
    - {name: O, point: [0, 0, 0]}
    - {name: A, point: [-0.06934, -0.00227, 0]}
    - {name: B, point: [-0.03635, 0.03273, 0]}
    - {name: C, point: [0.014, 0.072, 0]}
bodies:
  - name: b1
    mass: 0.04325
    inertia: [2.194e-06, 2.194e-06, 2.194e-06]
    position: [0.0009182485980307614, -5.674074562905483e-05, 0]
    orientation: {axis: [0, 0, 1], angle: -0.06171389001427645}
    markers:
      - {name: O, point: [-0.00092, 0.0, 0]}
      - {name: F, point: [0.00608, 0.0, 0]}
  - name: b2
    mass: 0.00365
    inertia: [4.41e-07, 4.41e-07, 4.41e-07]
    position: [-0.0044914333599330725, 0.0002775362557942899, 0]
    orientation: {axis: [0, 0, 1], angle: -0.06171389001427645}
    markers:
      - {name: F, point: [0.0115, 0.0, 0]}
      - {name: E, point: [-0.0165, 0.0, 0]}
  - name: b3
    mass: 0.02373
    inertia: [5.255e-06, 5.255e-06, 5.255e-06]
    position: [-0.014932680107501116, 0.031602654169133736, 0]
    orientation: {axis: [0, 0, 1], angle: 0.45527981916307037}
    markers:
      - {name: B, point: [-0.01874, 0.01043, 0]}
      - {name: E, point: [-0.01874, -0.02457, 0]}
      - {name: D, point: [0.0012600000000000007, -0.007569999999999999, 0]}
  - name: b4
    mass: 0.00706
    inertia: [5.667e-07, 5.667e-07, 5.667e-07]
    position: [-0.030222939830158887, 0.012071182356663938, 0]
    orientation: {axis: [0, 0, 1], angle: 0.7100333697097284}
    markers:
      - {name: G, point: [0.0, 0.00579, 0]}
      - {name: E, point: [0.0, -0.01421, 0]}
  - name: b5
    mass: 0.0705
    inertia: [1.169e-05, 1.169e-05, 1.169e-05]
    position: [-0.0446575851285552, 0.00044484734633101937, 0]
    orientation: {axis: [0, 0, 1], angle: 0.48736497954384256}
    markers:
      - {name: A, point: [-0.02308, 0.00916, 0]}
      - {name: G, point: [0.01692, 0.00916, 0]}
  - name: b6
    mass: 0.00706
    inertia: [5.667e-07, 5.667e-07, 5.667e-07]
    position: [-0.028543268536783597, -0.010722254707252287, 0]
    orientation: {axis: [0, 0, 1], angle: 1.0078790543839353}
    markers:
      - {name: H, point: [-0.00579, 0.0, 0]}
      - {name: E, point: [0.01421, 0.0, 0]}
  - name: b7
    mass: 0.05498
    inertia: [1.912e-05, 1.912e-05, 1.912e-05]
    position: [-0.06100930166728716, 0.007807597198208284, 0]
    orientation: {axis: [0, 0, 1], angle: 1.2305474445498212}
    markers:
      - {name: A, point: [-0.01228, 0.00449, 0]}
      - {name: H, point: [-0.01228, -0.03551, 0]}
joints:
  - {name: O1, type: revolute, i: ground.O, j: b1.O}
  - {name: F12, type: revolute, i: b1.F, j: b2.F}
  - {name: B3, type: revolute, i: ground.B, j: b3.B}
  - {name: A5, type: revolute, i: ground.A, j: b5.A}
  - {name: G45, type: revolute, i: b5.G, j: b4.G}
  - {name: A7, type: revolute, i: ground.A, j: b7.A}
  - {name: H67, type: revolute, i: b7.H, j: b6.H}
  - {name: E23, type: revolute, i: b3.E, j: b2.E}
  - {name: E24, type: revolute, i: b4.E, j: b2.E}
  - {name: E26, type: revolute, i: b6.E, j: b2.E}
forces:
  - {name: spring, type: spring_damper, i: ground.C, j: b3.D, stiffness: 4530, free_length: 0.07785}
  - {name: drive, type: point_torque, marker: b1.O, direction: [0, 0, 1], magnitude: 0.033}
simulation:
  t_end: 0.03
  output_interval: 0.0001
  rtol: 1.0e-10
  atol: 1.0e-10
