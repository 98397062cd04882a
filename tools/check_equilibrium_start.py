#!/usr/bin/python3
"""The equilibrium start of coupled runs (issue 12): before the manoeuvre begins every wheel
carries its static load, |F_z / F_z,static - 1| <= 0.002 at every sample before `--until`
(0.5 s: the paper's brake onset; its lane changes steer later still). The same check as
tests/integration/equilibrium_start_test.cpp, for the runs too large for make test.

usage: check_equilibrium_start.py RUN_DIR... [--until 0.5] [--tolerance 0.002]
Prints one line per run and exits 1 if any run misses the tolerance (2 if a folder has no
timeseries.csv)."""
import argparse
import csv
import sys
from pathlib import Path


def worst_deviation(timeseries: Path, until: float):
    with timeseries.open() as f:
        rows = csv.DictReader(f)
        time_key = next(c for c in rows.fieldnames if c.startswith("time"))
        columns = [c for c in rows.fieldnames if "fz_norm" in c]
        if len(columns) != 4:
            raise ValueError(f"{timeseries}: expected 4 *_fz_norm columns, found {columns}")
        worst, at = 0.0, (0.0, columns[0])
        for row in rows:
            t = float(row[time_key])
            if t >= until:
                break
            for c in columns:
                d = abs(float(row[c]) - 1.0)
                if d > worst:
                    worst, at = d, (t, c)
    return worst, at


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", type=Path)
    parser.add_argument("--until", type=float, default=0.5)
    parser.add_argument("--tolerance", type=float, default=0.002)
    args = parser.parse_args()
    failed = missing = 0
    for run in args.runs:
        ts = run / "timeseries.csv"
        if not ts.is_file():
            print(f"{run}: no timeseries.csv")
            missing += 1
            continue
        worst, (t, column) = worst_deviation(ts, args.until)
        ok = worst <= args.tolerance
        failed += not ok
        print(f"{'ok  ' if ok else 'FAIL'} {run.name}: largest |F_z/F_z,static - 1| before "
              f"{args.until:g} s = {worst:.2e} ({column} at {t:g} s)")
    if missing:
        sys.exit(2)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
