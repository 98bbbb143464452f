# A part that includes a part with a bad element value (bad_models/part_error_names_the_include_chain.yaml).
ground:
  markers: [{name: g}]
include:
  - {file: bad_spring_part.yaml, prefix: inner_}
