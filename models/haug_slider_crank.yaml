# Haug, Intermediate Dynamics (1992), Example 6.1.8, as in the SUNDIALS IDAS example
# idasSlCrank_dns: crank (inertia 1 about its pivot), rod (mass 1, inertia 2 about its slider
# end, which slides on the x axis), a spring-damper k = c = 1, free length 1, between the two
# midpoints, and a constant horizontal force 1 on the rod.
odyn: 1
name: haug_slider_crank
ground:
  markers:
    - {name: O, point: [0, 0, 0]}
    - {name: xaxis, point: [0, 0, 0], z_axis: [1, 0, 0], x_axis: [0, 1, 0]}
bodies:
  - name: crank
    mass: 1.0
    inertia: [1, 1, 1]
    orientation: {axis: [0, 0, 1], angle: 1.5707963267948966}
    markers:
      - {name: pivot, point: [0, 0, 0]}
      - {name: tip, point: [0.5, 0, 0]}
      - {name: mid, point: [0.25, 0, 0]}
  - name: rod
    mass: 1.0
    inertia: [2, 2, 2]
    position: [0.8660254037844386, 0, 0]            # cos(asin(-0.5))
    orientation: {axis: [0, 0, 1], angle: -0.5235987755982989}
    markers:
      - {name: tip, point: [-1, 0, 0]}
      - {name: end, point: [0, 0, 0]}
      - {name: mid, point: [-0.5, 0, 0]}
      - {name: load, point: [1, 0, 0]}
joints:
  - {name: crank_pivot, type: revolute, i: ground.O, j: crank.pivot}
  - {name: crank_rod, type: revolute, i: crank.tip, j: rod.tip}
  - {name: slider, type: point_on_line, i: ground.xaxis, j: rod.end}
forces:
  - {name: tsda, type: spring_damper, i: crank.mid, j: rod.mid, stiffness: 1, damping: 1, free_length: 1}
  - {name: push, type: point_force, marker: rod.load, direction: [1, 0, 0], magnitude: 1.0}
simulation:
  integrator: pece
  t_end: 10
  output_interval: 0.01
  rtol: 1.0e-10
  atol: 1.0e-10
