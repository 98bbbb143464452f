# expect: joint_stop_motion.yaml:10:44: joint_stop .stop.: motion must be rotation or translation, got .twist.
odyn: 1
ground:
  markers: [{name: O, point: [0, 0, 0]}]
bodies:
  - {name: b, mass: 1.0, inertia: [1, 1, 1], position: [0, 0, 0], markers: [{name: c, point: [0, 0, 0]}]}
joints:
  - {name: rail, type: translational, i: ground.O, j: b.c}
forces:
  - {name: stop, type: joint_stop, motion: twist, i: ground.O, j: b.c, lower: 0.1,
     stiffness: 1000}
