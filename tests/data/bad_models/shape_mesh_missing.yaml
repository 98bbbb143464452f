# expect: shape_mesh_missing.yaml:8:.*body 'arm'.*no_such_wheel.obj
bodies:
  - name: arm
    mass: 1
    inertia: [1, 1, 1]
    markers: [{name: o}]
    shapes:
      - {type: mesh, file: no_such_wheel.obj}
