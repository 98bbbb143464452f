"""Validates an odyn run summary against docs/summary.schema.json (the jsonschema package,
not odyn's code) and checks given fields. Usage: check_summary.py SUMMARY SCHEMA [key=json ...]
e.g. 'model="tab\\there"' compares the summary's model with that JSON value."""
import json
import sys

import jsonschema

summary_path, schema_path = sys.argv[1], sys.argv[2]
with open(summary_path, encoding="utf-8") as f:
    summary = json.load(f)  # fails on invalid JSON
with open(schema_path, encoding="utf-8") as f:
    schema = json.load(f)
jsonschema.validate(summary, schema)
# The model file's fingerprint, computed here independently (FNV-1a, 64 bit).
if summary["model_file"] is not None:
    h = 0xCBF29CE484222325
    with open(summary["model_file"], "rb") as f:
        for byte in f.read():
            h = ((h ^ byte) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    if summary["model_file_fnv1a64"] != f"{h:016x}":
        sys.exit(f"model_file_fnv1a64 {summary['model_file_fnv1a64']}, expected {h:016x}")
for expectation in sys.argv[3:]:
    key, want = expectation.split("=", 1)
    got = summary[key]
    if got != json.loads(want):
        sys.exit(f"{key}: {got!r}, expected {json.loads(want)!r}")
print(f"{summary_path}: valid against the schema; model {summary['model']!r}")
