# expect: inertia_count.yaml:5:14: body 'arm': 'inertia' needs 3 principal moments or 6 components
bodies:
  - name: arm
    mass: 1
    inertia: [1, 2]
