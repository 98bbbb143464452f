# Names a hand-written JSON summary got wrong (issue 17): a tab, quotes, a backslash, a slash,
# non-ASCII characters in the model's name; quotes and a slash in an
# element's (the spherical joint's name appears in no channel, the body's does).
odyn: 1
name: "tab\there \"quoted\" back\\slash a/b caf\u00e9 \xFF"
bodies:
  - name: "bob \"1\""
    mass: 1.0
    inertia: [0.1, 0.1, 0.1]
    position: [1, 0, 0]
    markers:
      - {name: p, point_global: [0, 0, 0]}
ground:
  markers:
    - {name: O, point: [0, 0, 0]}
joints:
  - {name: "pivot/1", type: spherical, i: ground.O, j: "bob \"1\".p"}
gravity: [0, -9.81, 0]
simulation:
  t_end: 0.1
