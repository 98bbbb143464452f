odyn: 1
name: two_arms
gravity: [0, 0, -9.81]
include:
  - {file: pendulum_part.yaml, prefix: left_}
  - {file: pendulum_part.yaml, prefix: right_, mirror_y: true}
  - {file: pendulum_part.yaml, prefix: moved_, position: [2, 0, 0]}
