#!/usr/bin/env python3
"""Figures of a vehicle run in the style of Fleissner et al. 2010, Figs. 8 and 11.

Usage: /usr/bin/python3 tools/plot_vehicle.py RUN_DIR [RUN_DIR ...]
Reads RUN_DIR/timeseries.csv and summary.json and writes RUN_DIR/figures/*.png:
  braking.png      longitudinal force rear tyre, speed, normalised normal force rear tyre,
                   relative wheel spin rear tyre (Fig. 8)
  lane_change.png  roll angle, lateral position, lateral force rear right tyre (Fig. 11)
With several run directories the curves are overlaid and the figures go to the first one.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_run(run_dir):
    with open(os.path.join(run_dir, "timeseries.csv")) as f:
        rows = list(csv.reader(f))
    header = [h.split("[")[0] for h in rows[0]]
    columns = {h: [float(r[i]) for r in rows[1:]] for i, h in enumerate(header)}
    with open(os.path.join(run_dir, "summary.json")) as f:
        summary = json.load(f)
    return columns, summary


def label(summary):
    if summary["manoeuvre"] == "braking":
        return "T = %g/%g N m" % (summary["brake_torque_front_Nm"], summary["brake_torque_rear_Nm"])
    return "v = %g m/s" % summary["entry_speed_m_s"]


def braking_figure(runs, out, labels=None):
    fig, axes = plt.subplots(2, 2, figsize=(10, 7))
    panels = [
        ("rear_left_fx", "longitudinal force rear tyre [N]"),
        ("speed", "longitudinal velocity [m/s]"),
        ("rear_left_fz_norm", "normalised normal force rear tyre [-]"),
        ("rear_left_spin_rel", "relative angular velocity rear tyre [-]"),
    ]
    for ax, (key, title) in zip(axes.flat, panels):
        for i, (columns, summary) in enumerate(runs):
            ax.plot(columns["time"], columns[key], label=labels[i] if labels else label(summary))
        ax.set_title(title)
        ax.set_xlabel("time [s]")
        ax.grid(True, alpha=0.3)
    axes.flat[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def lane_change_figure(runs, out, labels=None):
    fig, axes = plt.subplots(3, 1, figsize=(8, 9))
    for i, (columns, summary) in enumerate(runs):
        name = labels[i] if labels else label(summary)
        axes[0].plot(columns["time"], [r * 57.29578 for r in columns["roll"]], label=name)
        axes[1].plot(columns["x"], columns["y"], label=name)
        axes[2].plot(columns["time"], columns["rear_right_fy"], label=name)
    axes[0].set_title("roll angle [deg]")
    axes[0].set_xlabel("time [s]")
    axes[1].set_title("lateral position of the centre of gravity [m]")
    axes[1].set_xlabel("x [m]")
    axes[2].set_title("lateral force rear right tyre [N]")
    axes[2].set_xlabel("time [s]")
    for ax in axes:
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 64
    runs = [read_run(d) for d in argv[1:]]
    figures = os.path.join(argv[1], "figures")
    os.makedirs(figures, exist_ok=True)
    kind = runs[0][1]["manoeuvre"]
    if kind == "braking":
        braking_figure(runs, os.path.join(figures, "braking.png"))
    else:
        lane_change_figure(runs, os.path.join(figures, "lane_change.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
