# expect: tire_tir_unsupported.yaml:7:71: tire .tire.: .*unsupported.tir:15:1: coefficient QBZ8 = 0.01 is not supported
bodies:
  - name: wheel
    mass: 19.2
    inertia: [0.517, 0.91, 0.517]
    markers: [{name: hub, point: [0, 0, 0], z_axis: [0, 1, 0], x_axis: [1, 0, 0]}]
forces: [{name: tire, type: tire, hub: wheel.hub, road_mu: 0.85, tir: unsupported.tir}]
