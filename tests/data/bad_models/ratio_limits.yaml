# expect: ratio_limits.yaml:3:5: cvt_variator 'cvt': initial ratio 3.000000 is outside the limits
powertrain:
  - {name: cvt, type: cvt_variator, initial_ratio: 3.0}
