# A left wheel and its mirror image (a right wheel), each a free body on its tire: the reader
# must make the mirrored tire a right-side tire with its spin axis pointing right, so that the
# two wheels, rolling and sliding as mirror images, are loaded as mirror images.
odyn: 1
name: two_wheels
include:
  - {file: wheel_corner.yaml, prefix: left_}
  - {file: wheel_corner.yaml, prefix: right_, mirror_y: true}
