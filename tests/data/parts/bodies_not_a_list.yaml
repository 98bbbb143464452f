# A part whose 'bodies' is not a list (bad_models/part_bodies_not_a_list.yaml includes it).
bodies: 5
