# expect: not_a_map.yaml:2:1: the model file must be a map
- just
- a list
