# expect: parts/nameless_body_part.yaml:3:5: included part: every entry of 'bodies' needs a name
include:
  - {file: ../parts/nameless_body_part.yaml, prefix: a_}
