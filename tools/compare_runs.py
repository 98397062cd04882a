#!/usr/bin/env python3
"""Overlay finished vehicle runs in one figure and tabulate their summaries.

Usage: /usr/bin/python3 tools/compare_runs.py OUT_DIR RUN_DIR [RUN_DIR ...]
Writes into OUT_DIR:
  braking.png      (braking runs) longitudinal force, speed, normalised normal force and
                   relative wheel spin of the rear tyre, as in Fleissner et al. 2010, Figs. 8/9
  lane_change.png  (lane-change runs) roll angle, lateral position, lateral force of the rear
                   right tyre, as in Figs. 11 and 13
  tilt_table.png   (tilt tables) each wheel's normal force against the tilt angle
  steady_circle.png  (steady-state circles) normal forces, roll and steering against a_y
  summary.csv      one row per run: the key figures of each summary.json
  summary.md       the same as a Markdown table (also printed)
Runs of different manoeuvres may be mixed: each figure overlays the runs of its manoeuvre.
"""
import csv
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_vehicle  # noqa: E402

COLUMNS = [
    ("run", None),
    ("cargo", None),
    ("manoeuvre", "manoeuvre"),
    ("entry speed [m/s]", "entry_speed_m_s"),
    ("brake front/rear [N m]", None),
    ("stopping distance [m]", "stopping_distance_m"),
    ("mean deceleration [m/s^2]", "mean_deceleration_m_s2"),
    ("first front lock [s]", None),
    ("first rear lock [s]", None),
    ("min rear Fz/Fz,static [-]", None),
    ("peak roll [deg]", "peak_roll_angle_deg"),
    ("peak LTR front [-]", None),
    ("peak LTR rear [-]", None),
    ("peak lateral deviation [m]", "peak_lateral_deviation_m"),
    ("gates passed", "gates_passed"),
    ("SRT [g]", "static_rollover_threshold_g"),
    ("lift a_y [g]", "lift_lateral_acceleration_g"),
]

# each manoeuvre's figure: (file stem, drawing function); a lane change and a straight run share one
FIGURES = {
    "braking": ("braking", plot_vehicle.braking_figure),
    "tilt_table": ("tilt_table", plot_vehicle.tilt_table_figure),
    "steady_state_circle": ("steady_circle", plot_vehicle.steady_circle_figure),
}
OTHER = ("lane_change", plot_vehicle.lane_change_figure)


def cargo_of(run_dir):
    path = os.path.join(run_dir, "cosim.json")
    if not os.path.exists(path):
        return "rigid (vehicle model)"
    with open(path) as f:
        c = json.load(f)
    if c.get("cargo_model") == "rigid":
        return "rigid twin"
    if c.get("cargo_model") == "reduced":
        return "reduced model"
    return "%s (%d particles)" % (c.get("cargo_model", "?"), c.get("particles", 0))


def fmt(v):
    if v is None:
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return "%.4g" % v
    return str(v)


def row_of(run_dir, columns, summary):
    locks = summary.get("first_wheel_lock_time_s", {})
    rear = [t for k, t in locks.items() if k.startswith("rear") and t is not None]
    front = [t for k, t in locks.items() if k.startswith("front") and t is not None]
    ltr = summary.get("peak_load_transfer_ratio", {})
    values = {
        "run": summary.get("name") or os.path.basename(os.path.normpath(run_dir)),
        "cargo": cargo_of(run_dir),
        "brake front/rear [N m]": "%g/%g" % (summary.get("brake_torque_front_Nm", 0), summary.get("brake_torque_rear_Nm", 0)),
        "first front lock [s]": min(front) if front else None,
        "min rear Fz/Fz,static [-]": min(min(columns["rear_left_fz_norm"]), min(columns["rear_right_fz_norm"])),
        "first rear lock [s]": min(rear) if rear else None,
        "peak LTR front [-]": ltr.get("front"),
        "peak LTR rear [-]": ltr.get("rear"),
    }
    if summary.get("manoeuvre") == "braking":
        values["gates passed"] = None  # no gates on a braking run
    return [fmt(values[name]) if name in values else fmt(summary.get(key)) for name, key in COLUMNS]


def commit_of(summary):
    return (summary.get("provenance") or {}).get("commit", "unrecorded")


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 64
    out, run_dirs = argv[1], argv[2:]
    os.makedirs(out, exist_ok=True)
    runs = [plot_vehicle.read_run(d) for d in run_dirs]
    commits = {d: commit_of(r[1]) for d, r in zip(run_dirs, runs)}
    if len(set(commits.values())) > 1:
        sys.stderr.write("compare_runs: warning: the runs were made by different builds (%s); their "
                         "differences need not be the cargo's\n" %
                         ", ".join("%s: %s" % (d, c) for d, c in commits.items()))
    rows = [row_of(d, r[0], r[1]) for d, r in zip(run_dirs, runs)]
    labels = ["%s, %s" % (row[0], row[1]) for row in rows]
    figures = {}
    for i, r in enumerate(runs):
        figures.setdefault(FIGURES.get(r[1]["manoeuvre"], OTHER), []).append(i)
    for (stem, draw), chosen in figures.items():
        draw([runs[i] for i in chosen], os.path.join(out, stem + ".png"), [labels[i] for i in chosen])
    header = [name for name, _ in COLUMNS]
    with open(os.path.join(out, "summary.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    with open(os.path.join(out, "summary.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
