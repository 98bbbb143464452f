# A spatial four-bar whose four revolute axes are all parallel to z: Gruebler count -2, but
# mobility 1 with 3 redundant equations (odyn check names them). Gravity along -y.
odyn: 1
name: four_bar
gravity: [0, -9.81, 0]
ground:
  markers:
    - {name: A, point: [0, 0, 0]}
    - {name: D, point: [4, 0, 0]}
bodies:
  - name: crank                       # A (0,0) -> B (0.5, 1)
    mass: 1.0
    inertia: [0.01, 0.1041666667, 0.1041666667]
    position: [0.25, 0.5, 0]
    orientation: {axis: [0, 0, 1], angle: 1.1071487177940904}
    markers:
      - {name: p, point_global: [0, 0, 0]}
      - {name: q, point_global: [0.5, 1.0, 0]}
  - name: coupler                     # B (0.5, 1) -> C (3, 2)
    mass: 2.0
    inertia: [0.02, 1.2083333333, 1.2083333333]
    position: [1.75, 1.5, 0]
    orientation: {axis: [0, 0, 1], angle: 0.3805063771123649}
    markers:
      - {name: p, point_global: [0.5, 1.0, 0]}
      - {name: q, point_global: [3.0, 2.0, 0]}
  - name: rocker                      # D (4, 0) -> C (3, 2)
    mass: 1.5
    inertia: [0.015, 0.625, 0.625]
    position: [3.5, 1.0, 0]
    orientation: {axis: [0, 0, 1], angle: 2.0344439357957027}
    markers:
      - {name: p, point_global: [4.0, 0, 0]}
      - {name: q, point_global: [3.0, 2.0, 0]}
joints:
  - {name: rA, type: revolute, i: ground.A, j: crank.p}
  - {name: rB, type: revolute, i: crank.q, j: coupler.p}
  - {name: rC, type: revolute, i: coupler.q, j: rocker.q}
  - {name: rD, type: revolute, i: ground.D, j: rocker.p}
simulation:
  t_end: 3
  output_interval: 0.01
  rtol: 1.0e-10
  atol: 1.0e-10
