#!/usr/bin/env python3
"""Bode plot (magnitude in dB and phase) of an `odyn linearize` bode.csv.

usage: plot_bode.py DIR/bode.csv -o bode.png [-p "body.z/road" ...] [--title T]

Every output/input pair of the file is drawn unless -p picks some. Needs matplotlib (Debian's
python3-matplotlib: run with /usr/bin/python3).
"""
import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if len(rows) < 2:
        sys.exit(f"plot_bode: {path} has no frequencies")
    header, data = rows[0], [[float(x) for x in r] for r in rows[1:]]
    columns = {name: [r[k] for r in data] for k, name in enumerate(header)}
    pairs = [h[: -len(" magnitude_db")] for h in header if h.endswith(" magnitude_db")]
    return columns["frequency_hz"], columns, pairs


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("-p", "--pair", action="append", help='"output/input", repeatable (default: all)')
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    f, columns, pairs = read(a.csv)
    chosen = a.pair or pairs
    for p in chosen:
        if p not in pairs:
            sys.exit(f"plot_bode: no pair '{p}' in {a.csv} (it has: {', '.join(pairs)})")
    fig, (mag, phase) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    for p in chosen:
        mag.semilogx(f, columns[p + " magnitude_db"], label=p)
        phase.semilogx(f, columns[p + " phase_deg"], label=p)
    mag.set_ylabel("magnitude (dB)")
    phase.set_ylabel("phase (deg)")
    phase.set_xlabel("frequency (Hz)")
    for ax in (mag, phase):
        ax.grid(True, which="both", alpha=0.3)
    mag.legend(fontsize="small")
    if a.title:
        fig.suptitle(a.title)
    fig.tight_layout()
    fig.savefig(a.output, dpi=110)


if __name__ == "__main__":
    main()
