# expect: unknown_body_key.yaml:4:5: body 'arm': unknown key 'mas'; did you mean 'mass'\?
bodies:
  - name: arm
    mas: 1
    inertia: [1, 1, 1]
