# expect: inf_t_end.yaml:3:10: simulation: 't_end' must be a finite number, got '.inf'
simulation:
  t_end: .inf
