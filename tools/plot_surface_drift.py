#!/usr/bin/python3
"""Draw the free surface of the SPH liquid at rest over 10 s (docs/validation.md).

Reads the CSV that SphHydrostaticLong.FreeSurfaceDoesNotDriftOverTenSeconds writes when
CARGODYN_FIGURE_DIR is set (columns "time [s]" and the highest particle centre minus its start
[mm]) and writes the PNG with the test's tolerance, 0.1 dx = 1 mm, drawn as a band.

Usage:
  CARGODYN_FIGURE_DIR=/tmp/fig build/tests/test_validation_sph --gtest_filter='SphHydrostaticLong.*'
  /usr/bin/python3 tools/plot_surface_drift.py /tmp/fig/hydrostatic_surface_drift.csv \\
      docs/figures/hydrostatic_surface_drift.png
Run with Debian's /usr/bin/python3, which sees python3-matplotlib (architecture.md).
"""

import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)

TOLERANCE_MM = 1.0  # 0.1 dx, the test's bound


def read_series(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if len(rows) < 2 or len(rows[0]) != 2:
        raise SystemExit(f"{path}: expected a header and two columns (time, drift)")
    return [float(r[0]) for r in rows[1:]], [float(r[1]) for r in rows[1:]]


def main():
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    time, drift = read_series(sys.argv[1])
    fig, ax = plt.subplots(figsize=(7, 3.2))
    ax.axhspan(-TOLERANCE_MM, TOLERANCE_MM, color="tab:green", alpha=0.12,
               label="tolerance 0.1 dx = 1 mm")
    ax.plot([0.0] + time, [0.0] + drift, color="tab:blue", lw=1.2,
            label="highest particle centre (every 0.05 s)")
    ax.axhline(0.0, color="black", lw=0.5)
    ax.set_xlabel("time after settling [s]")
    ax.set_ylabel("surface drift [mm]")
    ax.set_xlim(0.0, max(time))
    ax.set_ylim(-1.5 * TOLERANCE_MM, 1.5 * TOLERANCE_MM)
    ax.set_title("SPH liquid at rest: 800 particles, dx = 1 cm, c0 = 10 m/s", fontsize=10)
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=120)


if __name__ == "__main__":
    main()
