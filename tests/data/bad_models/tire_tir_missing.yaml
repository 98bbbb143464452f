# expect: tire_tir_missing.yaml:7:56: tire .tire.: .*no_such.tir: cannot open the tire data file
bodies:
  - name: wheel
    mass: 19.2
    inertia: [0.517, 0.91, 0.517]
    markers: [{name: hub, point: [0, 0, 0], z_axis: [0, 1, 0], x_axis: [1, 0, 0]}]
forces: [{name: tire, type: tire, hub: wheel.hub, tir: no_such.tir}]
