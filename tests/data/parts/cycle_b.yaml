include:
  - {file: cycle_a.yaml, prefix: a_}
