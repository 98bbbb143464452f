"""python -m odyn study STUDY.yaml -o DIR [--workers N]: a parameter study from a file.

STUDY.yaml (paths relative to it):
    model: ../models/cvt_powertrain.yaml
    run: {t_end: 20}                      # Model.run's keywords
    parameters:                            # one of:
      grid: {clutch.mu: [0.06, 0.08], tire_fl.road_mu: [0.6, 0.9]}
      # latin_hypercube: {samples: 16, seed: 1, ranges: {clutch.mu: [0.06, 0.09]}}
      # list: [{clutch.mu: 0.07}, {clutch.mu: 0.08}]
    outputs:                               # column: {metric: channel, ...}
      lock_time: {time_to_reach: clutch.mode, value: 1}
      t_0_100: {time_to_reach: vehicle.speed_kmh, value: 100}
      v_at_10: {value_at: vehicle.speed_kmh, t: 10}
      top_speed: {maximum: vehicle.speed_kmh}

Writes DIR/study.csv (and DIR/study.parquet with pyarrow). Exit codes: 0 the study ran (its
failed runs are rows), 2 usage, 3 a bad study file.
"""
import argparse
import os
import sys

from . import studies as study_module

METRICS = {
    "value_at": lambda spec: study_module.value_at(spec["value_at"], float(spec["t"])),
    "time_to_reach": lambda spec: study_module.time_to_reach(spec["time_to_reach"], float(spec["value"])),
    "maximum": lambda spec: study_module.maximum(spec["maximum"]),
    "minimum": lambda spec: study_module.minimum(spec["minimum"]),
    "final": lambda spec: study_module.final(spec["final"]),
}


class StudyFileError(Exception):
    pass


def read_study(path):
    import yaml

    with open(path) as f:
        spec = yaml.safe_load(f) or {}
    if not isinstance(spec, dict) or "model" not in spec:
        raise StudyFileError(f"{path}: needs 'model:'")
    base = os.path.dirname(os.path.abspath(path))
    model = os.path.join(base, spec["model"])
    outputs = {}
    for name, metric in (spec.get("outputs") or {}).items():
        kinds = [k for k in metric if k in METRICS] if isinstance(metric, dict) else []
        if len(kinds) != 1:
            raise StudyFileError(f"{path}: output '{name}': give one of {', '.join(METRICS)} (got {metric})")
        try:
            outputs[name] = METRICS[kinds[0]](metric)
        except (KeyError, ValueError, TypeError) as e:
            raise StudyFileError(f"{path}: output '{name}': {kinds[0]} needs {e}") from None
    if not outputs:
        raise StudyFileError(f"{path}: needs 'outputs:'")
    p = spec.get("parameters") or {}
    if "grid" in p:
        design = study_module.grid(p["grid"])
    elif "latin_hypercube" in p:
        lhs = p["latin_hypercube"]
        design = study_module.latin_hypercube({k: tuple(v) for k, v in lhs["ranges"].items()}, int(lhs["samples"]),
                                              int(lhs.get("seed", 0)))
    elif "list" in p:
        design = list(p["list"])
    else:
        raise StudyFileError(f"{path}: parameters needs grid, latin_hypercube or list")
    return model, design, outputs, dict(spec.get("run") or {})


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m odyn", description="odyn parameter studies")
    sub = ap.add_subparsers(dest="command", required=True)
    s = sub.add_parser("study", help="run a parameter study file")
    s.add_argument("file")
    s.add_argument("-o", "--output", required=True)
    s.add_argument("--workers", type=int, default=None, help="Dask worker processes (0: in this process)")
    a = ap.parse_args(argv)
    try:
        model, design, outputs, run = read_study(a.file)
    except (OSError, StudyFileError) as e:
        print(f"odyn study: error: {e}", file=sys.stderr)
        return 3
    os.makedirs(a.output, exist_ok=True)
    table = study_module.study(model, design, outputs, workers=a.workers, run=run)
    table.to_csv(os.path.join(a.output, "study.csv"), index=False)
    try:
        table.to_parquet(os.path.join(a.output, "study.parquet"), index=False)
    except ImportError:
        pass
    failed = int((table["status"] != "ok").sum())
    print(f"{len(table)} runs, {failed} failed; wrote {os.path.join(a.output, 'study.csv')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
