# A wheel on a revolute to ground (its spin axis along +y, to the vehicle's left) with its
# tire on a flat road: included plain and mirrored by tests/data/parts/two_wheels.yaml.
bodies:
  - name: wheel
    mass: 19.2
    inertia: [0.517, 0.91, 0.517]
    position: [0, 0.73, 0.320]
    markers:
      - {name: hub, point_global: [0, 0.73, 0.320], z_axis: [0, 1, 0], x_axis: [1, 0, 0]}
ground:
  markers:
    - {name: axle, point: [0, 0.73, 0.320], z_axis: [0, 1, 0], x_axis: [1, 0, 0]}
forces:
  - {name: tire, type: tire, hub: wheel.hub, tir: ../../../models/tires/pacejka2006_205_60R15.tir, free_radius: 0.3414, road_mu: 0.85}
