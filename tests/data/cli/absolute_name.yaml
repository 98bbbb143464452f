# A model whose name is an absolute path with non-ASCII characters: results stay inside -o.
odyn: 1
name: "/tmp/odyn_absolute_escape\xFF\u00e9"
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
