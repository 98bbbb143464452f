# expect: parts/bodies_not_a_list.yaml:2:9: included part: 'bodies' must be a list
include:
  - {file: ../parts/bodies_not_a_list.yaml, prefix: a_}
