#!/usr/bin/env python3
"""Figures of a vehicle run in the style of Fleissner et al. 2010, Figs. 8 and 11.

Usage: /usr/bin/python3 tools/plot_vehicle.py RUN_DIR [RUN_DIR ...]
Reads RUN_DIR/timeseries.csv and summary.json and writes RUN_DIR/figures/*.png:
  braking.png      longitudinal force rear tyre, speed, normalised normal force rear tyre,
                   relative wheel spin rear tyre (Fig. 8)
  lane_change.png  roll angle, lateral position, lateral force rear right tyre (Fig. 11)
  tilt_table.png   every wheel's normal force against the platform's tilt angle, the lifts
                   and the static rollover threshold marked
  steady_circle.png  every wheel's normal force, the roll angle and the steering angle against
                   the lateral acceleration, the first lift marked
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


WHEELS = ["front_left", "front_right", "rear_left", "rear_right"]


def tilt_table_figure(runs, out, labels=None):
    """One run: every wheel's normal force against the tilt. Several: the high (left) side's
    load, front and rear wheel, one colour per run, so that the runs stay apart."""
    fig, ax = plt.subplots(figsize=(8, 5.5))
    notes = []
    for i, (columns, summary) in enumerate(runs):
        tilt = [t * 57.29578 for t in columns["road_tilt"]]
        name = labels[i] if labels else summary.get("name", str(i))
        if len(runs) == 1:
            for w, colour in zip(WHEELS, ["C0", "C1", "C2", "C3"]):
                ax.plot(tilt, [f / 1000.0 for f in columns[w + "_fz"]], color=colour,
                        label=w.replace("_", " "))
                lift = summary.get("lift_angle_deg", {}).get(w)
                if lift is not None:
                    ax.axvline(lift, color=colour, alpha=0.5)
        else:
            colour = "C%d" % i
            for w, style in (("front_left", "-"), ("rear_left", "--")):
                ax.plot(tilt, [f / 1000.0 for f in columns[w + "_fz"]], style, color=colour,
                        label="%s, %s" % (name, w.replace("_", " ")))
            if summary.get("last_lift_angle_deg") is not None:
                ax.axvline(summary["last_lift_angle_deg"], color=colour, alpha=0.4)
        last = summary.get("last_lift_angle_deg")
        if last is not None:
            notes.append("%s: rollover %.2f deg, SRT %.3f g = %.2f m/s$^2$ (%s)" % (
                name if len(runs) > 1 else "", last, summary["static_rollover_threshold_g"],
                summary["srt_lateral_acceleration_m_s2"], summary["srt_verdict"]))
    if notes:
        ax.text(0.02, 0.03, "\n".join(n.lstrip(": ") for n in notes), transform=ax.transAxes,
                fontsize=7, va="bottom", bbox=dict(facecolor="white", alpha=0.8, edgecolor="0.8"))
    ax.set_xlabel("tilt angle of the platform [deg]")
    ax.set_ylabel("normal force [kN]")
    ax.set_title("tilt table: wheel normal forces (left side rises)" if len(runs) == 1 else
                 "tilt table: the high-side wheels' normal forces (left side rises)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def steady_circle_figure(runs, out, labels=None):
    fig, axes = plt.subplots(3, 1, figsize=(8, 10), sharex=True)
    for i, (columns, summary) in enumerate(runs):
        name = labels[i] if labels else summary.get("name", str(i))
        # the manoeuvre proper: from the end of the hold on the circle
        keep = [k for k, t in enumerate(columns["time"]) if t >= 5.0]
        ay = [columns["lateral_acceleration"][k] for k in keep]
        for w, colour in zip(WHEELS, ["C0", "C1", "C2", "C3"]):
            axes[0].plot(ay, [columns[w + "_fz"][k] / 1000.0 for k in keep], color=colour,
                         label=w.replace("_", " ") + ("" if len(runs) == 1 else " (%s)" % name))
        axes[1].plot(ay, [columns["roll"][k] * 57.29578 for k in keep], label=name)
        axes[2].plot(ay, [columns["steering_angle"][k] * 57.29578 for k in keep], label=name)
        lift = summary.get("lift_lateral_acceleration_m_s2")
        if lift is not None:
            for ax in axes:
                ax.axvline(lift, color="k", alpha=0.3)
            axes[0].annotate("first lift (%s): %.2f m/s$^2$ = %.3f g\nroll gradient %.1f deg/g, "
                             "understeer gradient %.2f deg/g" % (
                                 summary["first_lift_wheel"], lift,
                                 summary["lift_lateral_acceleration_g"],
                                 summary["roll_gradient_deg_per_g"],
                                 summary["understeer_gradient_deg_per_g"]),
                             xy=(0.03, 0.06 + 0.14 * i), xycoords="axes fraction", fontsize=8)
    axes[0].set_title("steady-state circle (%g m): wheel normal forces [kN]" %
                      runs[0][1].get("circle_radius_m", 0))
    axes[1].set_title("roll angle [deg]")
    axes[2].set_title("road-wheel steering angle [deg]")
    axes[2].set_xlabel("lateral acceleration, speed x yaw rate [m/s$^2$]")
    for ax in axes:
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=8, loc="upper left")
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
    elif kind == "tilt_table":
        tilt_table_figure(runs, os.path.join(figures, "tilt_table.png"))
    elif kind == "steady_state_circle":
        steady_circle_figure(runs, os.path.join(figures, "steady_circle.png"))
    else:
        lane_change_figure(runs, os.path.join(figures, "lane_change.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
