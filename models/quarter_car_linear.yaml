# The quarter car of quarter_car_bump.yaml (300 kg sprung, 40 kg unsprung, suspension 20 kN/m
# and 1500 N s/m, tire 200 kN/m, no gravity) with the road's height an input: for linear
# analysis, e.g. the body's and the wheel's response to the road (docs/linear.md):
#   odyn linearize models/quarter_car_linear.yaml --outputs body.z,wheel.z,body.az -o out/qc
odyn: 1
name: quarter_car_linear
ground:
  markers:
    - {name: O, point: [0, 0, 0]}
bodies:
  - name: road
    mass: 1.0
    inertia: [1, 1, 1]
    position: [0, 0, 0]
    markers:
      - {name: p, point: [0, 0, 0]}
  - name: wheel
    mass: 40.0
    inertia: [1, 1, 1]
    position: [0, 0, 0.3]
    markers:
      - {name: p, point: [0, 0, 0]}
  - name: body
    mass: 300.0
    inertia: [10, 10, 10]
    position: [0, 0, 0.8]
    markers:
      - {name: p, point: [0, 0, 0]}
joints:
  - {name: road_slide, type: translational, i: ground.O, j: road.p}
  - {name: wheel_slide, type: translational, i: ground.O, j: wheel.p}
  - {name: body_slide, type: translational, i: ground.O, j: body.p}
drivers:
  - {name: road_input, type: translation, i: ground.O, j: road.p, function: {input: {name: road, initial: 0}}}
forces:
  - {name: tire, type: spring_damper, i: road.p, j: wheel.p, stiffness: 2.0e5, damping: 0, free_length: 0.3}
  - {name: suspension, type: spring_damper, i: wheel.p, j: body.p, stiffness: 2.0e4, damping: 1500, free_length: 0.5}
simulation:
  t_end: 3
  output_interval: 0.01
