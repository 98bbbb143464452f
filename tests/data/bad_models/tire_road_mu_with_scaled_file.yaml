# expect: tire_road_mu_with_scaled_file.yaml:7:95: tire .tire.: road_mu sets LMUX and LMUY, but the TIR file scales friction itself \(LMUX = 0.900000, LMUY = 1.000000\)
bodies:
  - name: wheel
    mass: 19.2
    inertia: [0.517, 0.91, 0.517]
    markers: [{name: hub, point: [0, 0, 0], z_axis: [0, 1, 0], x_axis: [1, 0, 0]}]
forces: [{name: tire, type: tire, hub: wheel.hub, tir: ../tires/scaled_friction.tir, road_mu: 0.85}]
