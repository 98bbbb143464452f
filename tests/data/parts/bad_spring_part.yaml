# A part with a bad element value (bad_models/part_element_names_the_part_file.yaml includes it).
bodies:
  - name: b
    mass: 1
    inertia: [1, 1, 1]
    markers: [{name: m}]
forces:
  - name: s
    type: spring_damper
    i: b.m
    j: ground.g
    stiffness: lots
