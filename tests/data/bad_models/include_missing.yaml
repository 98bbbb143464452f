# expect: include_missing.yaml:3:12: include entry: .*no_such_corner.yaml' does not exist
include:
  - {file: no_such_corner.yaml, prefix: fl_}
