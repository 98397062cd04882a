#!/usr/bin/env python3
"""The rollover study's table and figure (issue 14, docs/results.md).

Usage: /usr/bin/python3 tools/plot_rollover.py RESULTS_DIR
Reads RESULTS_DIR/<manoeuvre>_<tank>_<cargo>_<fill>/summary.json (the runs of
scripts/run-rollover-study) and writes into RESULTS_DIR:
  rollover.csv      one row per run: manoeuvre, tank, cargo, fill, threshold [g] and [m/s^2],
                    first lifting wheel and its tilt angle, verdict, threshold / the rigid twin's
  rollover.md       the same as a Markdown table
  srt_vs_fill.png   the tilt table's SRT against the fill level, one line per cargo, one panel
                    per tank, UN R111's 4 m/s^2 marked (and the circle's lift, where it ran)
"""
import csv
import json
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

G = 9.80665
NAME = re.compile(r"^(tilt|circle)_(cyl3|box1)_(granular|liquid|rigid_granular|rigid_liquid)_(\d+)$")
TANKS = {"cyl3": "cylinder, three compartments", "box1": "box, one compartment"}
CARGOS = {"granular": "granulate", "liquid": "liquid (SPH)", "rigid_granular": "rigid twin of the granulate",
          "rigid_liquid": "rigid twin of the liquid"}
STYLE = {"granular": ("C1", "o-"), "liquid": ("C0", "s-"), "rigid_granular": ("C1", "o--"),
         "rigid_liquid": ("C0", "s--")}


def threshold_g(manoeuvre, summary):
    """The run's rollover threshold in g, or None when nothing lifted."""
    if manoeuvre == "tilt":
        return summary.get("static_rollover_threshold_g")
    return summary.get("lift_lateral_acceleration_g")


def read_runs(folder):
    runs = []
    for name in sorted(os.listdir(folder)):
        match = NAME.match(name)
        path = os.path.join(folder, name, "summary.json")
        if not match or not os.path.exists(path):
            continue
        with open(path) as f:
            summary = json.load(f)
        manoeuvre, tank, cargo, fill = match.groups()
        runs.append({"manoeuvre": manoeuvre, "tank": tank, "cargo": cargo, "fill": int(fill),
                     "g": threshold_g(manoeuvre, summary), "summary": summary})
    return runs


def twin_ratio(run, runs):
    """Threshold over that of the same tank and fill's rigid twin of the same cargo."""
    if run["cargo"].startswith("rigid_") or run["g"] is None:
        return None
    for other in runs:
        if (other["manoeuvre"], other["tank"], other["fill"], other["cargo"]) == (
                run["manoeuvre"], run["tank"], run["fill"], "rigid_" + run["cargo"]) and other["g"]:
            return run["g"] / other["g"]
    return None


def write_table(runs, folder):
    rows = []
    for r in runs:
        s = r["summary"]
        ratio = twin_ratio(r, runs)
        verdict = s.get("srt_verdict") if r["manoeuvre"] == "tilt" else s.get("end_reason")
        first = s.get("first_lift_angle_deg")
        rows.append([r["manoeuvre"], r["tank"], CARGOS[r["cargo"]], r["fill"],
                     "" if r["g"] is None else "%.4f" % r["g"],
                     "" if r["g"] is None else "%.3f" % (r["g"] * G),
                     s.get("first_lift_wheel") or "",
                     "" if first is None else "%.2f" % first,
                     "" if first is None else "%.4f" % math.tan(math.radians(first)),
                     verdict or "", "" if ratio is None else "%.3f" % ratio])
    header = ["manoeuvre", "tank", "cargo", "fill [%]", "threshold [g]", "threshold [m/s^2]",
              "first lift", "first lift [deg]", "tan(first lift) [g]", "verdict / end",
              "of the rigid twin"]
    with open(os.path.join(folder, "rollover.csv"), "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(header)
        writer.writerows(rows)
    with open(os.path.join(folder, "rollover.md"), "w") as f:
        f.write("| " + " | ".join(header) + " |\n|" + "---|" * len(header) + "\n")
        for row in rows:
            f.write("| " + " | ".join(str(x) for x in row) + " |\n")


def plot(runs, folder):
    tanks = [t for t in TANKS if any(r["tank"] == t for r in runs)]
    if not tanks:
        return
    fig, axes = plt.subplots(1, len(tanks), figsize=(6.5 * len(tanks), 5), squeeze=False, sharey=True)
    for ax, tank in zip(axes[0], tanks):
        for manoeuvre, marker_fill in (("tilt", True), ("circle", False)):
            for cargo in CARGOS:
                points = sorted((r["fill"], r["g"]) for r in runs if r["tank"] == tank and
                                r["cargo"] == cargo and r["manoeuvre"] == manoeuvre and r["g"])
                if not points:
                    continue
                colour, style = STYLE[cargo]
                ax.plot([p[0] for p in points], [p[1] for p in points], style, color=colour,
                        markerfacecolor=colour if marker_fill else "white",
                        label=CARGOS[cargo] + ("" if manoeuvre == "tilt" else ", circle lift"))
        ax.axhline(4.0 / G, color="k", linestyle=":", label="UN R111: 4 m/s$^2$")
        ax.set_title("static rollover threshold, " + TANKS[tank])
        ax.set_xlabel("fill level at 10 t [%]")
        ax.set_ylabel("SRT = tan(tilt at lift) [g]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "srt_vs_fill.png"), dpi=120)
    plt.close(fig)


def main(argv):
    if len(argv) != 2:
        print(__doc__)
        return 64
    runs = read_runs(argv[1])
    write_table(runs, argv[1])
    plot(runs, argv[1])
    print("%d runs: %s" % (len(runs), os.path.join(argv[1], "rollover.md")))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
