#!/usr/bin/python3
"""Overlay the wall force of a push, cargodyn against LIGGGHTS, and measure the agreement.

usage: liggghts_push_compare.py OUT.png LABEL:OURS_RUN_DIR:LIGGGHTS_PUSH_TXT[:PANEL] [...]
                                 [--panels "TITLE 1|TITLE 2"] [--json OUT.json]
  OURS_RUN_DIR       a cargodyn run folder (timeseries.csv: force_tank_x = the cargo's force on
                     the tank in tank axes, > 0 when the tank brakes; summary.json: cargo_mass_kg)
  LIGGGHTS_PUSH_TXT  in.push's push.txt: time since the push, F_x, F_y, F_z of f_tank (the force
                     of the particles on the mesh, the same sign as ours: + x under a push along +x)
  PANEL              the subplot (0, 1, ...) of the case; each cargodyn run is drawn once per panel
Both are normalised by m a, a = 6 m/s^2 (--accel). Prints, per case, the means of F_x/(m a) over
the windows 0-0.05, 0.05-0.2, 0.2-0.5 s and the peak, ours, LIGGGHTS and the relative difference
(ours - LIGGGHTS) / LIGGGHTS, as a Markdown table; writes them to --json.
"""
import argparse
import csv
import json
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

WINDOWS = [(0.0, 0.05), (0.05, 0.2), (0.2, 0.5)]


def read_ours(run_dir):
    with open(f"{run_dir}/timeseries.csv") as f:
        rows = list(csv.reader(f))
    names = [re.sub(r"\s*\[.*\]$", "", h).strip() for h in rows[0]]
    data = np.array([[float(v) for v in r] for r in rows[1:] if r])
    col = {n: data[:, k] for k, n in enumerate(names)}
    with open(f"{run_dir}/summary.json") as f:
        summary = json.load(f)
    mass = summary.get("cargo_mass_kg") or summary["cargo"]["cargo_mass_kg"]
    return col["time"], col["force_tank_x"], col["force_tank_z"], float(mass)


def read_liggghts(path):
    data = np.loadtxt(path)
    data = data[data[:, 0] > 1e-9]  # the row at the instant of the push is the force before it
    return data[:, 0], data[:, 1], data[:, 3]


def window_mean(t, f, lo, hi):
    sel = (t > lo + 1e-9) & (t <= hi + 1e-9)
    return float(np.mean(f[sel])) if sel.any() else float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("cases", nargs="+")
    ap.add_argument("--accel", type=float, default=6.0)
    ap.add_argument("--json")
    ap.add_argument("--title", default="Push at 6 m/s², same settled bed: cargodyn hertz_sjkr vs LIGGGHTS 3.8 cohesion sjkr")
    ap.add_argument("--panels", default="", help="titles of the subplots, separated by |")
    a = ap.parse_args()

    titles = a.panels.split("|") if a.panels else [""]
    fig, axes = plt.subplots(1, len(titles), figsize=(9 * len(titles) if len(titles) == 1 else 7 * len(titles), 5),
                             sharey=True, squeeze=False)
    axes = axes[0]
    colours = ["tab:blue", "tab:red", "tab:green", "tab:purple", "tab:orange", "tab:brown"]
    drawn = set()
    results = {}
    print("| case | quantity | " + " | ".join(f"mean {lo:g}–{hi:g} s" for lo, hi in WINDOWS)
          + " | peak | time of peak |")
    print("|---|---|" + "---|" * (len(WINDOWS) + 2))
    for k, case in enumerate(a.cases):
        fields = case.split(":")
        label, ours_dir, lig_txt = fields[:3]
        panel = int(fields[3]) if len(fields) > 3 else 0
        ax = axes[panel]
        t_o, fx_o, fz_o, mass = read_ours(ours_dir)
        t_l, fx_l, fz_l = read_liggghts(lig_txt)
        ma = mass * a.accel
        yo, yl = fx_o / ma, fx_l / ma
        c = colours[k % len(colours)]
        if (panel, ours_dir) not in drawn:
            drawn.add((panel, ours_dir))
            ax.plot(t_o, yo, color=c, lw=2.2, alpha=0.6, label=f"cargodyn, {label.split(',')[0]}")
        ax.plot(t_l, yl, color=c, lw=1.0, ls="--", label=f"LIGGGHTS 3.8, {label}")
        r = {"mass_kg": mass, "windows": [], "ours_rest_fz_over_mg": float(-fz_o[0] / (mass * 9.80665))}
        rows = {"cargodyn": [], "LIGGGHTS": [], "difference": []}
        for lo, hi in WINDOWS:
            mo, ml = window_mean(t_o, yo, lo, hi), window_mean(t_l, yl, lo, hi)
            r["windows"].append({"from_s": lo, "to_s": hi, "ours": mo, "liggghts": ml, "relative_difference": (mo - ml) / ml})
            rows["cargodyn"].append(f"{mo:.3f}")
            rows["LIGGGHTS"].append(f"{ml:.3f}")
            rows["difference"].append(f"{(mo - ml) / ml * 100:+.1f} %")
        po, pl = float(yo.max()), float(yl.max())
        to, tl = float(t_o[np.argmax(yo)]), float(t_l[np.argmax(yl)])
        r["peak"] = {"ours": po, "liggghts": pl, "relative_difference": (po - pl) / pl, "ours_time_s": to, "liggghts_time_s": tl}
        # the whole history: root mean square of the difference on the common 1 ms grid
        grid = np.arange(0.001, min(t_o[-1], t_l[-1]) + 1e-9, 0.001)
        diff = np.interp(grid, t_o, yo) - np.interp(grid, t_l, yl)
        r["rms_difference"] = float(np.sqrt(np.mean(diff ** 2)))
        results[label] = r
        print(f"| {label} | cargodyn | " + " | ".join(rows["cargodyn"]) + f" | {po:.3f} | {to * 1e3:.0f} ms |")
        print(f"| {label} | LIGGGHTS | " + " | ".join(rows["LIGGGHTS"]) + f" | {pl:.3f} | {tl * 1e3:.0f} ms |")
        print(f"| {label} | difference | " + " | ".join(rows["difference"]) + f" | {(po - pl) / pl * 100:+.1f} % | |")
        print(f"<!-- {label}: m = {mass:.4f} kg, rms of the difference of F_x/(m a) over 0-{grid[-1]:.3f} s: {r['rms_difference']:.3f} -->")
    for ax, title in zip(axes, titles):
        ax.axhline(1.0, color="grey", lw=0.6)
        ax.set_xlabel("time since the push [s]")
        ax.set_title(title, fontsize=10)
        ax.legend(fontsize=8, loc="lower right")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("F_x / (m a)")
    fig.suptitle(a.title, fontsize=11)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    if a.json:
        with open(a.json, "w") as f:
            json.dump(results, f, indent=2)


if __name__ == "__main__":
    main()
