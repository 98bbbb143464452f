# expect: bad_integrator.yaml:3:15: simulation: integrator must be pece, ida, ida-dense or fixed, got .rk4.
simulation:
  integrator: rk4
