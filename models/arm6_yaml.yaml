# The arm of arm6.urdf written out by hand (link frames at zero joint angles: rotations
# about y by the cumulative origin pitch; joints on the links' frame origins). Used to check
# the URDF import: both must fall the same way under gravity (tests: urdf_matches_yaml).
odyn: 1
name: arm6_yaml
gravity: [0, 0, -9.81]
ground:
  markers:
    - {name: j1, point: [0, 0, 0], z_axis: [0, 0, 1]}
bodies:
  - name: link1
    mass: 2.0
    inertia: [0.02, 0.021, 0.004]
    position: [0, 0, 0.14999999999999999]
    orientation: {axis: [0, 1, 0], angle: 0}
    markers:
      - {name: in, point_global: [0, 0, 0], z_axis: [0, 0, 1]}
      - {name: out, point_global: [0, 0, 0.29999999999999999], z_axis: [0, 1, 0]}
  - name: link2
    mass: 1.8
    inertia: [0.018, 0.017, 0.0035]
    position: [0.12622064772118446, 0, 0.38104534588022093]
    orientation: {axis: [0, 1, 0], angle: 1}
    markers:
      - {name: in, point_global: [0, 0, 0.29999999999999999], z_axis: [0, 1, 0]}
      - {name: out, point_global: [0.25244129544236893, 0, 0.46209069176044193], z_axis: [0, 1, 0]}
  - name: link3
    mass: 1.5
    inertia: [0.014, 0.013, 0.003]
    position: [0.40206554343297707, 0, 0.47270127201059736]
    orientation: {axis: [0, 1, 0], angle: 1.5}
    markers:
      - {name: in, point_global: [0.25244129544236893, 0, 0.46209069176044193], z_axis: [0, 1, 0]}
      - {name: out, point_global: [0.55168979142358521, 0, 0.48331185226075279], z_axis: [0.99749498660405445, 0, 0.070737201667702906]}
  - name: link4
    mass: 1.2
    inertia: [0.011, 0.012, 0.0025]
    position: [0.70131403941419335, 0, 0.49392243251090823]
    orientation: {axis: [0, 1, 0], angle: 1.5}
    markers:
      - {name: in, point_global: [0.55168979142358521, 0, 0.48331185226075279], z_axis: [0.99749498660405445, 0, 0.070737201667702906]}
      - {name: out, point_global: [0.85093828740480149, 0, 0.50453301276106366], z_axis: [0, 1, 0]}
  - name: link5
    mass: 1.0
    inertia: [0.009, 0.0085, 0.002]
    position: [0.98461939141401678, 0, 0.57257243097490029]
    orientation: {axis: [0, 1, 0], angle: 1.1000000000000001}
    markers:
      - {name: in, point_global: [0.85093828740480149, 0, 0.50453301276106366], z_axis: [0, 1, 0]}
      - {name: out, point_global: [1.1183004954232321, 0, 0.64061184918873681], z_axis: [0.45359612142557731, 0, -0.89120736006143542]}
  - name: link6
    mass: 0.6
    inertia: [0.005, 0.0055, 0.0012]
    position: [1.2519815994324475, 0, 0.70865126740257345]
    orientation: {axis: [0, 1, 0], angle: 1.1000000000000001}
    markers:
      - {name: in, point_global: [1.1183004954232321, 0, 0.64061184918873681], z_axis: [0.45359612142557731, 0, -0.89120736006143542]}
joints:
  - {name: j1, type: revolute, i: ground.j1, j: link1.in}
  - {name: j2, type: revolute, i: link1.out, j: link2.in}
  - {name: j3, type: revolute, i: link2.out, j: link3.in}
  - {name: j4, type: revolute, i: link3.out, j: link4.in}
  - {name: j5, type: revolute, i: link4.out, j: link5.in}
  - {name: j6, type: revolute, i: link5.out, j: link6.in}
simulation:
  t_end: 0.5
  output_interval: 0.01
  rtol: 1.0e-12
  atol: 1.0e-12
