# expect: yaml_syntax.yaml:5:1: YAML syntax error
odyn: 1
bodies:
  - {name: arm, mass: 1, inertia: [1, 1, 1]
