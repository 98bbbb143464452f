#!/usr/bin/python3
"""The paper's comparison (section 4, Figs 5 to 8): a wide-open-throttle launch of the coupled
vehicle, with coupling (a) and coupling (b), against the powertrain-only model.

Usage:
  tools/launch_comparison.py DIR [-o OUTDIR]

DIR holds the results of tools/run-launch-comparison.sh: vehicle14_cvt.csv (coupling b),
vehicle14_cvt_halfshafts.csv (coupling a), cvt_powertrain.csv (powertrain only, Table 2) and,
optionally, matched/cvt_powertrain.csv (powertrain only with the multibody car's mass and
rolling radius). Writes fig5_engine_torque.png, fig6_vehicle_speed.png,
fig7_longitudinal_acceleration.png, fig8_longitudinal_displacement.png, fig_pitch_loads.png,
launch_metrics.md and launch_metrics.json into OUTDIR (default DIR).

Run with Debian's /usr/bin/python3 (python3-matplotlib); nothing else is needed.
"""
import argparse
import csv
import json
import math
import os
import sys


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names = [h.split(" [")[0] for h in rows[0]]
    cols = list(zip(*[[float(x) for x in r] for r in rows[1:]]))
    return {n: list(c) for n, c in zip(names, cols)}


class Run:
    """One result file with the channels the comparison needs, under common names."""

    def __init__(self, label, path, coupled):
        self.label, self.coupled = label, coupled
        d = read_csv(path)
        self.t = d["time"]
        self.torque = d["engine.torque"]
        self.rpm = d["engine.speed_rpm"]
        self.locked = d["clutch.locked"]
        if coupled:
            self.speed = d["vehicle.speed"]
            self.ax = d["vehicle.ax"]
            x0 = d["vehicle.x"][0]
            self.disp = [x - x0 for x in d["vehicle.x"]]
            self.pitch = [math.degrees(p) for p in d["vehicle.pitch"]]  # results are in rad
            self.fz_front = d["tire_fl.Fz"]
            self.fz_rear = d["tire_rl.Fz"]
            self.slip_front = d["tire_fl.slip_ratio"]
        else:
            self.speed = d["vehicle.speed"]
            self.ax = d["vehicle.acceleration"]
            self.disp = d["vehicle.distance"]
            self.pitch = None

    def crossing(self, series, level):
        for k in range(1, len(self.t)):
            if series[k - 1] < level <= series[k]:
                f = (level - series[k - 1]) / (series[k] - series[k - 1])
                return self.t[k - 1] + f * (self.t[k] - self.t[k - 1])
        return None

    def metrics(self):
        m = {}
        lock = next((t for t, l in zip(self.t, self.locked) if l >= 0.5), None)
        m["clutch_lock_s"] = lock
        before = [k for k, t in enumerate(self.t) if lock is None or t <= lock]
        kf = max(before, key=lambda k: self.rpm[k])
        m["flare_rpm"] = self.rpm[kf]
        m["flare_time_s"] = self.t[kf]
        after = [k for k in before if k >= kf]
        m["dip_rpm"] = min(self.rpm[k] for k in after) if after else None
        m["peak_engine_torque_Nm"] = max(self.torque)
        m["peak_ax_ms2"] = max(self.ax)
        m["t_peak_ax_s"] = self.t[max(range(len(self.ax)), key=lambda k: self.ax[k])]
        win = [a for t, a in zip(self.t, self.ax) if 3.0 <= t <= 6.0]
        m["mean_ax_3_6s_g"] = sum(win) / len(win) / 9.80665 if win else None
        m["t_0_60kmh_s"] = self.crossing(self.speed, 60 / 3.6)
        m["t_0_100kmh_s"] = self.crossing(self.speed, 100 / 3.6)
        m["speed_end_kmh"] = 3.6 * self.speed[-1]
        m["distance_end_m"] = self.disp[-1]
        m["max_rpm_after_lock"] = max((r for t, r in zip(self.t, self.rpm) if lock is not None and t > lock), default=None)
        if self.coupled:
            m["peak_pitch_deg"] = min(self.pitch)  # ISO: nose up is negative
            k = max(range(len(self.ax)), key=lambda i: self.ax[i])
            m["front_load_at_peak_ax_N"] = self.fz_front[k]
            m["rear_load_at_peak_ax_N"] = self.fz_rear[k]
            m["front_load_static_N"] = self.fz_front[0]
            m["rear_load_static_N"] = self.fz_rear[0]
            m["peak_front_slip_ratio"] = max(self.slip_front)
        return m


def plot(runs, attr, ylabel, title, path, only_coupled=False):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 4.2))
    styles = ["-", "--", ":", "-."]
    for run, ls in zip(runs, styles):
        if only_coupled and not run.coupled:
            continue
        ax.plot(run.t, getattr(run, attr), ls, label=run.label, linewidth=1.4)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_pitch_loads(runs, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    for run, ls in zip([r for r in runs if r.coupled], ["-", "--"]):
        axes[0].plot(run.t, run.pitch, ls, label=run.label)
        axes[1].plot(run.t, run.fz_front, ls, label=run.label + " front")
        axes[1].plot(run.t, run.fz_rear, ls, label=run.label + " rear")
        axes[2].plot(run.t, run.slip_front, ls, label=run.label)
    axes[0].set_ylabel("pitch [deg] (ISO, nose down +)")
    axes[1].set_ylabel("tire load per wheel [N]")
    axes[2].set_ylabel("front slip ratio [-]")
    axes[2].set_xlabel("time [s]")
    for a in axes:
        a.grid(True, alpha=0.3)
        a.legend(fontsize=8)
    fig.suptitle("Coupled launch: pitch, load transfer and driven-wheel slip")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def fmt(v, p=3):
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.{p}g}" if abs(v) < 1e4 else f"{v:.0f}"
    return str(v)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir")
    ap.add_argument("-o", "--output", default=None)
    a = ap.parse_args(argv)
    out = a.output or a.dir
    os.makedirs(out, exist_ok=True)
    runs = [
        Run("coupled (b), monolithic", os.path.join(a.dir, "vehicle14_cvt.csv"), True),
        Run("coupled (a), half-shafts", os.path.join(a.dir, "vehicle14_cvt_halfshafts.csv"), True),
        Run("powertrain only (Table 2)", os.path.join(a.dir, "cvt_powertrain.csv"), False),
    ]
    matched = os.path.join(a.dir, "matched", "cvt_powertrain.csv")
    if os.path.exists(matched):
        runs.append(Run("powertrain only, matched m and r", matched, False))
    plot(runs, "torque", "engine torque [N m]", "Fig. 5: engine torque, WOT launch", os.path.join(out, "fig5_engine_torque.png"))
    for r in runs:
        r.speed_kmh = [3.6 * v for v in r.speed]
    plot(runs, "speed_kmh", "vehicle speed [km/h]", "Fig. 6: vehicle speed", os.path.join(out, "fig6_vehicle_speed.png"))
    plot(runs, "ax", "longitudinal acceleration [m/s^2]", "Fig. 7: longitudinal acceleration (coupled)",
         os.path.join(out, "fig7_longitudinal_acceleration.png"), only_coupled=True)
    plot(runs, "disp", "longitudinal displacement [m]", "Fig. 8: longitudinal displacement (coupled)",
         os.path.join(out, "fig8_longitudinal_displacement.png"), only_coupled=True)
    plot_pitch_loads(runs, os.path.join(out, "fig_pitch_loads.png"))
    metrics = {r.label: r.metrics() for r in runs}
    with open(os.path.join(out, "launch_metrics.json"), "w") as f:
        json.dump(metrics, f, indent=2)
    keys = list(next(iter(metrics.values())).keys())
    extra = [k for m in metrics.values() for k in m if k not in keys]
    keys += sorted(set(extra), key=extra.index)
    lines = ["| quantity | " + " | ".join(metrics) + " |", "|---|" + "---|" * len(metrics)]
    for k in keys:
        lines.append(f"| {k} | " + " | ".join(fmt(m.get(k)) for m in metrics.values()) + " |")
    with open(os.path.join(out, "launch_metrics.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main(sys.argv[1:])
