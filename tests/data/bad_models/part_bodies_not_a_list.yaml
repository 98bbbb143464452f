# expect: part_bodies_not_a_list.yaml:[0-9]+:[0-9]+: included part: 'bodies' must be a list
include:
  - {file: ../parts/bodies_not_a_list.yaml, prefix: a_}
