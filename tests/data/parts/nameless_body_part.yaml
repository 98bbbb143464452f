# A part whose body has no name (bad_models/part_body_without_name.yaml includes it).
bodies:
  - mass: 1
    inertia: [1, 1, 1]
