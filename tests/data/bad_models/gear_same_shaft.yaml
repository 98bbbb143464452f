# expect: gear_same_shaft.yaml:4:5: gear 'g': input and output are the same shaft \('w'\)
powertrain:
  - {name: w, type: shaft, inertia: 1.0}
  - {name: g, type: gear, input: w, output: w, ratio: 2.0}
