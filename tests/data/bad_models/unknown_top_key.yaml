# expect: unknown_top_key.yaml:3:1: model: unknown key .bodys.; did you mean .bodies.\?
odyn: 1
bodys:
  - {name: arm, mass: 1, inertia: [1, 1, 1]}
