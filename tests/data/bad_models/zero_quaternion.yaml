# expect: zero_quaternion.yaml:3:5: body 'arm': orientation quaternion is zero or not finite
bodies:
  - name: arm
    mass: 1
    inertia: [1, 1, 1]
    orientation: [0, 0, 0, 0]
