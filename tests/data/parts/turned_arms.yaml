odyn: 1
name: turned_arms
gravity: [0, 0, -9.81]
include:
  - {file: pendulum_part.yaml, prefix: left_}
  - {file: pendulum_part.yaml, prefix: turned_, position: [1, 2, 0], orientation: {axis: [0, 0, 1], angle: 1.5707963267948966}}
