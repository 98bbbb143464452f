# A model whose name tries to leave the output folder: results must stay inside -o.
odyn: 1
name: "../../escaped\tname,with\ncontrol"
bodies:
  - name: bob
    mass: 1.0
    inertia: [0.1, 0.1, 0.1]
    position: [1, 0, 0]
    markers:
      - {name: p, point_global: [0, 0, 0]}
ground:
  markers:
    - {name: O, point: [0, 0, 0]}
joints:
  - {name: pivot, type: spherical, i: ground.O, j: bob.p}
gravity: [0, -9.81, 0]
simulation:
  t_end: 0.1
