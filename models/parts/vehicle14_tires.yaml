# The four 205/60R15 Magic Formula tires of the Table 1 car on a flat road (vehicle.md
# section 4): coefficients from the TIR file, free radius 0.3414 m (so that the front wheel
# centres sit at 0.320 m under the static load), friction scaled to the road's mu 0.85.
# Right-side tires mirror the left-hand data.
forces:
  - {name: tire_fl, type: tire, hub: fl_wheel.hub, tir: ../tires/pacejka2006_205_60R15.tir, free_radius: 0.3414, road_mu: 0.85}
  - {name: tire_fr, type: tire, hub: fr_wheel.hub, side: right, tir: ../tires/pacejka2006_205_60R15.tir, free_radius: 0.3414, road_mu: 0.85}
  - {name: tire_rl, type: tire, hub: rl_wheel.hub, tir: ../tires/pacejka2006_205_60R15.tir, free_radius: 0.3414, road_mu: 0.85}
  - {name: tire_rr, type: tire, hub: rr_wheel.hub, side: right, tir: ../tires/pacejka2006_205_60R15.tir, free_radius: 0.3414, road_mu: 0.85}
