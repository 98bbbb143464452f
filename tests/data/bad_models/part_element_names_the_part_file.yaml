# expect: parts/bad_spring_part.yaml:12:16: spring_damper 'p_s': 'stiffness' must be a number, got 'lots' \(included from .*part_element_names_the_part_file.yaml:7:5\)
# An error in an included part's element names the part's file with its line (it named the
# including file with the part's line numbers).
ground:
  markers: [{name: g}]
include:
  - {file: ../parts/bad_spring_part.yaml, prefix: p_}
