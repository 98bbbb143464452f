odyn: 1
