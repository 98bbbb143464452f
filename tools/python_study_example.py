#!/usr/bin/env python3
"""docs/python.md's worked study: the coupled car (models/vehicle14_cvt.yaml), clutch
friction x tire road friction, 4 x 4 runs of the 20 s WOT launch on a Dask LocalCluster;
clutch lock time and 0-100 km/h time. Writes DIR/study.csv, DIR/study.parquet and the plot
DIR/study.png (matplotlib in the environment).
usage: python_study_example.py SOURCE_DIR DIR [WORKERS]
"""
import os
import sys
import time

import odyn


def main():
    source, out = sys.argv[1], sys.argv[2]
    workers = int(sys.argv[3]) if len(sys.argv) > 3 else 2
    os.makedirs(out, exist_ok=True)
    design = []
    for mu in (0.060, 0.073, 0.086, 0.100):
        for road in (0.5, 0.65, 0.8, 0.95):
            design.append({"clutch.mu": mu, **{f"tire_{c}.road_mu": road for c in ("fl", "fr", "rl", "rr")}})
    outputs = {
        "lock_time_s": odyn.time_to_reach("clutch.mode", 1),
        "t_0_100_s": odyn.time_to_reach("vehicle.speed_kmh", 100),
        "speed_20s_kmh": odyn.value_at("vehicle.speed_kmh", 20.0),
    }
    t0 = time.perf_counter()
    table = odyn.study(os.path.join(source, "models", "vehicle14_cvt.yaml"), design, outputs, workers=workers,
                       run={"t_end": 20}, parquet=os.path.join(out, "study.parquet"))
    wall = time.perf_counter() - t0
    table = table.rename(columns={"tire_fl.road_mu": "road_mu"}).drop(
        columns=[f"tire_{c}.road_mu" for c in ("fr", "rl", "rr")])
    table.to_csv(os.path.join(out, "study.csv"), index=False)
    print(table[["clutch.mu", "road_mu", *outputs, "status", "wall_seconds"]].to_string(index=False))
    print(f"{len(table)} runs on {workers} workers: {wall:.1f} s wall, {table['wall_seconds'].sum():.1f} s of runs")
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, column, label in ((axes[0], "lock_time_s", "clutch lock time (s)"), (axes[1], "t_0_100_s", "0-100 km/h (s)")):
        for road, group in table.groupby("road_mu"):
            ax.plot(group["clutch.mu"], group[column], "o-", label=f"road mu {road}")
        ax.set_xlabel("clutch friction coefficient")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize="small")
    fig.suptitle("Coupled car, WOT launch: clutch friction x road friction (odyn.study, 16 runs)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "study.png"), dpi=110)


if __name__ == "__main__":
    main()
