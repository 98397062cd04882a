#!/usr/bin/env python3
"""The reduced cargo against the particle runs it stands for (docs/results.md, issue 15).

Usage: /usr/bin/python3 tools/reduced_table.py OUT.md PARTICLE_RUN:REDUCED_RUN [...]
For each pair: the headline numbers of both (stopping distance and min rear F_z/F_z,static of
a braking; peak roll and peak rear load-transfer ratio of a lane change), the reduced run's
deviation from the particle run, and both wall times. Writes OUT.md (a Markdown table) and
prints it.
"""
import csv
import json
import os
import sys


def min_rear(run):
    """The smallest rear normal force over static after t = 0."""
    with open(os.path.join(run, "timeseries.csv")) as f:
        rows = csv.DictReader(f)
        return min(min(float(r["rear_left_fz_norm[-]"]), float(r["rear_right_fz_norm[-]"]))
                   for r in rows if float(r["time[s]"]) >= 0.0)


def figures(run):
    with open(os.path.join(run, "summary.json")) as f:
        s = json.load(f)
    with open(os.path.join(run, "cosim.json")) as f:
        c = json.load(f)
    out = {"wall": c["wall_time_s"], "simulated": c["simulated_time_s"]}
    if s["manoeuvre"] == "braking":
        out["stopping distance [m]"] = s["stopping_distance_m"]
        out["min rear Fz/Fz,static"] = min_rear(run)
    else:
        out["peak roll [deg]"] = s["peak_roll_angle_deg"]
        out["peak rear LTR"] = s["peak_load_transfer_ratio"]["rear"]
    return s["name"], out


def main():
    out_file, pairs = sys.argv[1], sys.argv[2:]
    lines = ["| particle run | quantity | particles | reduced | deviation | wall time particles / reduced |",
             "|---|---|---|---|---|---|"]
    for pair in pairs:
        particle_dir, reduced_dir = pair.split(":")
        name, p = figures(particle_dir)
        _, r = figures(reduced_dir)
        for key in p:
            if key in ("wall", "simulated"):
                continue
            deviation = (r[key] - p[key]) / abs(p[key])
            lines.append("| %s | %s | %.4g | %.4g | %+.1f %% | %.0f s / %.2f s (%.0fx real time) |" % (
                name, key, p[key], r[key], 100.0 * deviation, p["wall"], r["wall"], r["simulated"] / r["wall"]))
    text = "\n".join(lines) + "\n"
    with open(out_file, "w") as f:
        f.write(text)
    print(text, end="")


if __name__ == "__main__":
    main()
