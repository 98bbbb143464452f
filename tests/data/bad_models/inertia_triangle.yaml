# expect: inertia_triangle.yaml:3:5: body 'arm': principal moments .* violate the triangle inequality
bodies:
  - name: arm
    mass: 1
    inertia: [1, 1, 3]
