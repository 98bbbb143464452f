#!/usr/bin/env bash
# The results formats of `odyn run` (issue 17), checked with h5py through check_hdf5.py:
#   1. the same run written as CSV and as HDF5 holds the same values, units and names;
#   2. --channels selects the same columns in both formats: time first, then exactly the
#      channels matching the globs, in model order;
#   3. a run stopped by its wall-time limit (exit 4) leaves a readable HDF5 file.
# Usage: run_formats.sh ODYN MODEL WORK_DIR CHECKER
set -euo pipefail
odyn=$1 model=$2 work=$3 checker=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work"
stem=$(basename "$model" .yaml)
common=(--t-end 0.5 --quiet --no-metrics)  # a 0.5 s run is too short for the step steer's metrics
"$odyn" run "$model" -o csv "${common[@]}" >/dev/null
"$odyn" run "$model" -o h5 "${common[@]}" --format hdf5 >/dev/null
/usr/bin/python3 "$checker" same "csv/$stem.csv" "h5/$stem.h5"

globs='chassis.[xyz],tire_??.Fz,*.slip_angle'
"$odyn" run "$model" -o csv_sel "${common[@]}" --channels "$globs" >/dev/null
"$odyn" run "$model" -o h5_sel "${common[@]}" --channels "$globs" --format hdf5 >/dev/null
/usr/bin/python3 "$checker" same "csv_sel/$stem.csv" "h5_sel/$stem.h5"
header=$(head -1 "csv_sel/$stem.csv")
want='time [s],chassis.x [m],chassis.y [m],chassis.z [m],tire_fl.Fz [N],tire_fl.slip_angle [rad],tire_fr.Fz [N],tire_fr.slip_angle [rad],tire_rl.Fz [N],tire_rl.slip_angle [rad],tire_rr.Fz [N],tire_rr.slip_angle [rad],vehicle.slip_angle [rad]'
if [[ $header != "$want" ]]; then
  echo "FAIL: --channels $globs gave the header"; echo "  $header"; echo "expected"; echo "  $want"; exit 1
fi
# The selected columns equal the full run's.
/usr/bin/python3 - "csv/$stem.csv" "csv_sel/$stem.csv" <<'PY'
import csv, sys
full = list(csv.reader(open(sys.argv[1])))
sel = list(csv.reader(open(sys.argv[2])))
cols = [full[0].index(h) for h in sel[0]]
assert len(full) == len(sel), (len(full), len(sel))
for a, b in zip(full, sel):
    assert [a[c] for c in cols] == b, "a selected column differs from the full run's"
print(f"selected: {len(cols)} columns equal to the full run's over {len(sel) - 1} rows")
PY

set +e
"$odyn" run "$model" -o stopped --quiet --no-metrics --format hdf5 --t-end 100 --max-wall-time 1 >stopped.log 2>&1
rc=$?
set -e
if (( rc != 4 )); then echo "FAIL: the wall-time-limited run exited $rc, expected 4"; cat stopped.log; exit 1; fi
grep -q "wall-clock limit" stopped.log || { echo "FAIL: no reason given"; cat stopped.log; exit 1; }
/usr/bin/python3 "$checker" readable "stopped/$stem.h5" 5
echo "PASS"
