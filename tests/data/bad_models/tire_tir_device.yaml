# expect: tire_tir_device.yaml:7:56: tire .tire.: /dev/zero: cannot read the tire data file: not a regular file
bodies:
  - name: wheel
    mass: 19.2
    inertia: [0.517, 0.91, 0.517]
    markers: [{name: hub, point: [0, 0, 0], z_axis: [0, 1, 0], x_axis: [1, 0, 0]}]
forces: [{name: tire, type: tire, hub: wheel.hub, tir: /dev/zero}]
