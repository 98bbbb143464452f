# expect: part_body_without_name.yaml:[0-9]+:[0-9]+: included part: every entry of 'bodies' needs a name
include:
  - {file: ../parts/nameless_body_part.yaml, prefix: a_}
