#!/usr/bin/env bash
# Runs a model and validates its summary against docs/summary.schema.json with Debian's
# jsonschema (issue 17). Usage: run_summary_check.sh ODYN MODEL OUTDIR SCHEMA [key=json ...]
set -eu
odyn=$1 model=$2 out=$3 schema=$4
shift 4
rm -rf "$out"
"$odyn" run "$model" -o "$out" --quiet --set simulation.t_end=0.05 --set simulation.rtol=1e-7
summary=$(ls "$out"/*_summary.json | head -1)
/usr/bin/python3 "$(dirname "$0")/check_summary.py" "$summary" "$schema" "$@"
