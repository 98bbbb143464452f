# A deliberately stalling model for the watchdog test: a 1 kg mass on a 1e14 N/m spring
# (period 0.6 us) asked for 10 s. An explicit integrator is stability-limited to steps of
# about 1e-8 s, so the run would need some 1e9 steps: the watchdog must stop it at once.
odyn: 1
name: stalling_stiff_oscillator
ground:
  markers:
    - {name: O, point: [0, 0, 0]}
bodies:
  - name: mass
    mass: 1.0
    inertia: [1, 1, 1]
    position: [0, 0, 1.001]
    markers:
      - {name: p, point: [0, 0, 0]}
joints:
  - {name: slide, type: translational, i: ground.O, j: mass.p}
forces:
  - {name: spring, type: spring_damper, i: ground.O, j: mass.p, stiffness: 1.0e14, damping: 0, free_length: 1.0}
simulation:
  t_end: 10
  output_interval: 0.01
