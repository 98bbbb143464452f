# expect: tire_negative_mu.yaml:7:10: tire 'tire': friction scaling LMUX, LMUY \(and road_mu\) must be >= 0
bodies:
  - name: wheel
    mass: 19.2
    inertia: [0.517, 0.91, 0.517]
    markers: [{name: hub, point: [0, 0, 0], z_axis: [0, 1, 0], x_axis: [1, 0, 0]}]
forces: [{name: tire, type: tire, hub: wheel.hub, road_mu: -0.5}]
