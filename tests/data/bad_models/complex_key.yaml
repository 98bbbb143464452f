# expect: complex_key.yaml:[0-9]+:[0-9]+: malformed model file: bad conversion
odyn: 1
? [a, b]
: 1
