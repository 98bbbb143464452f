# A model file written for a newer reader (format version 2): loads, with a warning.
odyn: 2
bodies:
  - {name: ball, type: point_mass, mass: 1, markers: [{name: c}]}
