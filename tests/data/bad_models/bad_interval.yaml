# expect: bad_interval.yaml:3:3: simulation: t_end must be >= 0 and output_interval, rtol, atol > 0
simulation:
  output_interval: 0
