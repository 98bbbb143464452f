# expect: wrong_type_bool.yaml:3:51: lumped_vehicle 'car': 'rigid_tire' must be true or false
powertrain:
  - {name: car, type: lumped_vehicle, rigid_tire: maybe}
