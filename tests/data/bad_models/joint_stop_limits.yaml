# expect: joint_stop_limits.yaml:10:5: joint_stop .stop.: lower must be below upper
odyn: 1
ground:
  markers: [{name: O, point: [0, 0, 0]}]
bodies:
  - {name: b, mass: 1.0, inertia: [1, 1, 1], position: [0, 0, 0], markers: [{name: c, point: [0, 0, 0]}]}
joints:
  - {name: rail, type: translational, i: ground.O, j: b.c}
forces:
  - {name: stop, type: joint_stop, motion: translation, i: ground.O, j: b.c, lower: 0.1, upper: -0.1,
     stiffness: 1000}
