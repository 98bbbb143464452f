#!/usr/bin/python3
"""Plot named channels of odyn CSV results against time.

Usage:
  tools/plot.py RESULTS.csv [MORE.csv ...] -c CHANNEL [-c CHANNEL ...] -o OUT.png [--title T] [--degrees]

Each channel is a column name without its unit (for example "slider.x"); every CSV is overlaid
in the same axes, one subplot per channel. Results hold angles in rad and rates in rad/s;
--degrees plots those channels in deg and deg/s. Run with Debian's /usr/bin/python3 (it has
python3-matplotlib); the script depends on nothing else.
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise SystemExit(f"plot.py: {path}: empty file")
    header = rows[0]
    names = [h.split(" [")[0] for h in header]
    units = [h[h.find("[") + 1 : h.rfind("]")] if "[" in h else "" for h in header]
    cols = list(zip(*[[float(x) for x in r] for r in rows[1:]])) if len(rows) > 1 else [[] for _ in header]
    return {n: (u, list(c)) for n, u, c in zip(names, units, cols)}


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv", nargs="+")
    ap.add_argument("-c", "--channel", action="append", required=True)
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--title", default="")
    ap.add_argument("--time", default="time", help="abscissa channel (default: time)")
    ap.add_argument("--degrees", action="store_true", help="plot rad and rad/s channels in deg and deg/s")
    a = ap.parse_args(argv)
    data = [(p, read_csv(p)) for p in a.csv]
    fig, axes = plt.subplots(len(a.channel), 1, figsize=(8, 2.6 * len(a.channel)), sharex=True, squeeze=False)
    for ax, ch in zip(axes[:, 0], a.channel):
        for path, d in data:
            if ch not in d:
                raise SystemExit(f"plot.py: {path}: no channel '{ch}' (have: {', '.join(d)})")
            unit, y = d[ch]
            if a.degrees and unit in ("rad", "rad/s", "rad/s^2"):
                y = [v * 180.0 / math.pi for v in y]
                unit = "deg" + unit[3:]
            ax.plot(d[a.time][1], y, label=os.path.join(os.path.basename(os.path.dirname(path)), os.path.basename(path)))
            ax.set_ylabel(f"{ch} [{unit}]")
        ax.grid(True, alpha=0.3)
        if len(data) > 1:
            ax.legend(fontsize=8)
    axes[-1, 0].set_xlabel(f"{a.time} [{data[0][1][a.time][0]}]")
    if a.title:
        fig.suptitle(a.title)
    fig.tight_layout()
    fig.savefig(a.output, dpi=110)
    print(f"wrote {a.output}")


if __name__ == "__main__":
    main(sys.argv[1:])
