# expect: parts/bad_spring_part.yaml:12:16: spring_damper 'outer_inner_s': 'stiffness' must be a number, got 'lots' \(included from .*parts/bad_nested_outer.yaml:5:5, from .*part_error_names_the_include_chain.yaml:7:5\)
# An error two parts deep names the inner part's file and line, then each include site up to
# this file.
ground:
  markers: [{name: g}]
include:
  - file: ../parts/bad_nested_outer.yaml
    prefix: outer_
