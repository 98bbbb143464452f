#!/usr/bin/env bash
# Kills a running simulation with a signal and checks that every row of its CSV that was
# written is complete (issue 18): rows are handed to the OS whole, so a kill leaves no torn
# row. Usage: run_kill_test.sh ODYN MODEL OUTDIR SIGNAL [hdf5 CHECKER]
# With hdf5, the results are HDF5 and CHECKER (tests/results/check_hdf5.py) must read them
# after the kill: every dataset the same length, time increasing (issue 17).
set -u
odyn=$1 model=$2 out=$3 sig=$4 format=${5:-csv} checker=${6:-}
rm -rf "$out"
if [[ $format == hdf5 ]]; then
  "$odyn" run "$model" -o "$out" --quiet --format hdf5 >/dev/null 2>&1 &
  pid=$!
  # HDF5 rows are appended as each chunk of 512 rows fills and at least every 2 s: wait for
  # the file, then for two such appends.
  for _ in $(seq 1 1200); do [[ -n $(ls "$out"/*.h5 2>/dev/null) ]] && break; sleep 0.05; done
  sleep 4.5
  kill "-$sig" "$pid" 2>/dev/null
  wait "$pid"
  echo "killed with SIG$sig (exit $?)"
  exec /usr/bin/python3 "$checker" readable "$(ls "$out"/*.h5 | head -1)" 2
fi
"$odyn" run "$model" -o "$out" --quiet >/dev/null 2>&1 &
pid=$!
# Wait for some rows (up to 60 s: a sanitizer build on a loaded machine is slow), then kill.
for _ in $(seq 1 1200); do
  csv=$(ls "$out"/*.csv 2>/dev/null | head -1)
  if [[ -n "$csv" ]] && (( $(wc -l < "$csv") > 20 )); then break; fi
  sleep 0.05
done
kill "-$sig" "$pid" 2>/dev/null
wait "$pid"
rc=$?
csv=$(ls "$out"/*.csv | head -1)
rows=$(wc -l < "$csv")
if (( rows < 21 )); then echo "only $rows rows were written before the kill"; exit 1; fi
if [[ $(tail -c 1 "$csv" | od -An -c | tr -d ' ') != '\n' ]]; then echo "the last row is torn"; exit 1; fi
fields=$(head -1 "$csv" | awk -F, '{print NF}')
bad=$(awk -F, -v n="$fields" 'NF != n' "$csv" | wc -l)
if (( bad > 0 )); then echo "$bad rows do not have $fields fields"; exit 1; fi
# A catchable stop (SIGTERM, SIGINT) ends the run cleanly: exit 128 + the signal's number and
# a valid summary that says it was interrupted (issue 17). SIGKILL leaves no summary.
if [[ "$sig" == TERM || "$sig" == INT ]]; then
  want=$((128 + $(kill -l "$sig")))
  if (( rc != want )); then echo "exit $rc after SIG$sig, expected $want"; exit 1; fi
  summary=$(ls "$out"/*_summary.json 2>/dev/null | head -1)
  if [[ -z "$summary" ]]; then echo "no summary after SIG$sig"; exit 1; fi
  if ! /usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if d["interrupted"] and not d["completed"] and d["termination"].find("interrupted") >= 0 else 1)' "$summary"; then
    echo "the summary does not say the run was interrupted"; exit 1
  fi
fi
echo "killed with SIG$sig (exit $rc) after $rows complete rows of $fields fields"
