include:
  - {file: cycle_b.yaml, prefix: b_}
