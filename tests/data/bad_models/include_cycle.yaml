# expect: cycle_b.yaml:2:5: include entry: .*cycle_a.yaml' includes itself \(cycle: include_cycle.yaml -> cycle_a.yaml -> cycle_b.yaml -> cycle_a.yaml\)
include:
  - {file: ../parts/cycle_a.yaml}
