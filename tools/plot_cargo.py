#!/usr/bin/python3
"""Plot the cargo wrench and energy of one or more cargodyn runs.

Reads RUN_DIR/timeseries.csv (header cells "name [unit]", as io::CsvWriter writes them) and
writes RUN_DIR/figures/cargo_force.png with three panels over time: force components, torque
components and kinetic energy. Columns that a run did not write are left out of the figure.

Usage: /usr/bin/python3 tools/plot_cargo.py RUN_DIR [RUN_DIR ...]
Run with Debian's /usr/bin/python3, which sees python3-matplotlib (architecture.md).
"""

import csv
import json
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)

HEADER_CELL = re.compile(r"^\s*([^\[]+?)\s*(?:\[(.*)\])?\s*$")

# (panel title, y label, column groups); each group is (frame, [column names])
FORCE_COLUMNS = [("world", ["force_world_x", "force_world_y", "force_world_z"]),
                 ("tank", ["force_tank_x", "force_tank_y", "force_tank_z"])]
TORQUE_COLUMNS = [("world", ["torque_world_x", "torque_world_y", "torque_world_z"]),
                  ("tank", ["torque_tank_x", "torque_tank_y", "torque_tank_z"])]
ENERGY_COLUMNS = ["kinetic_energy"]
COMPONENT_COLOURS = {"x": "tab:red", "y": "tab:green", "z": "tab:blue"}


class PlotError(Exception):
    """A run folder cannot be plotted; the message says which file and why."""


def run_name(run_dir):
    """The scenario's [run] name from summary.json (the folder may still have its temporary name)."""
    try:
        with open(os.path.join(run_dir, "summary.json")) as f:
            return json.load(f).get("name") or os.path.basename(os.path.normpath(run_dir))
    except (OSError, ValueError):
        return os.path.basename(os.path.normpath(run_dir))


def read_timeseries(path):
    """Return ({name: [values]}, {name: unit}) from a CSV whose header cells carry units."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise PlotError(f"{path}: cannot read: {e.strerror}") from e
    if not rows:
        raise PlotError(f"{path}: empty file (expected a header line 'time [s],...')")

    names, units = [], {}
    for cell in rows[0]:
        m = HEADER_CELL.match(cell)
        name = m.group(1) if m else cell.strip()
        names.append(name)
        units[name] = (m.group(2) or "") if m else ""
    if "time" not in names:
        raise PlotError(f"{path}:1: expected a column 'time [s]', found {', '.join(rows[0])}")

    columns = {name: [] for name in names}
    for line_no, row in enumerate(rows[1:], start=2):
        if not row:
            continue
        if len(row) != len(names):
            raise PlotError(f"{path}:{line_no}: expected {len(names)} values, found {len(row)}")
        for name, text in zip(names, row):
            try:
                columns[name].append(float(text))
            except ValueError as e:
                raise PlotError(f"{path}:{line_no}: column '{name}': expected a number, "
                                f"found '{text}'") from e
    return columns, units


def unit_of(units, names, fallback):
    """The unit shared by the plotted columns, or the fallback when none is given."""
    found = [units[n] for n in names if units.get(n)]
    return found[0] if found else fallback


def plot_vector_panel(ax, columns, units, groups, quantity, fallback_unit):
    """Plot the x/y/z components of each frame present; return the columns drawn."""
    time = columns["time"]
    drawn = []
    for frame, names in groups:
        present = [n for n in names if n in columns]
        for name in present:
            component = name[-1]
            style = "-" if frame == "world" else "--"
            ax.plot(time, columns[name], style, color=COMPONENT_COLOURS.get(component),
                    linewidth=1.0, label=f"{component} ({frame})")
        drawn += present
    ax.set_ylabel(f"{quantity} [{unit_of(units, drawn, fallback_unit)}]")
    if drawn:
        ax.legend(loc="best", fontsize="small", ncol=2)
    else:
        ax.text(0.5, 0.5, f"no {quantity.lower()} columns in timeseries.csv",
                ha="center", va="center", transform=ax.transAxes, color="grey")
    return drawn


def plot_run(run_dir):
    """Write RUN_DIR/figures/cargo_force.png; return its path."""
    path = os.path.join(run_dir, "timeseries.csv")
    if not os.path.isfile(path):
        raise PlotError(f"{path}: file not found (is {run_dir} a cargodyn run folder?)")
    columns, units = read_timeseries(path)
    if not columns["time"]:
        raise PlotError(f"{path}: no data rows after the header")

    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(8.0, 9.0), constrained_layout=True)
    fig.suptitle(f"Cargo wrench: {run_name(run_dir)}")

    # force and torque about the tank's reference point, world frame solid, tank frame dashed
    plot_vector_panel(axes[0], columns, units, FORCE_COLUMNS, "Force", "N")
    plot_vector_panel(axes[1], columns, units, TORQUE_COLUMNS, "Torque", "N m")

    # kinetic energy of the cargo relative to the tank
    energy = [n for n in ENERGY_COLUMNS if n in columns]
    for name in energy:
        values = [v if math.isfinite(v) else float("nan") for v in columns[name]]
        axes[2].plot(columns["time"], values, color="black", linewidth=1.0)
    axes[2].set_ylabel(f"Kinetic energy [{unit_of(units, energy, 'J')}]")
    if not energy:
        axes[2].text(0.5, 0.5, "no kinetic_energy column in timeseries.csv", ha="center",
                     va="center", transform=axes[2].transAxes, color="grey")
    axes[2].set_xlabel(f"Time [{units.get('time') or 's'}]")

    for ax in axes:
        ax.grid(True, linewidth=0.3)

    out_dir = os.path.join(run_dir, "figures")
    os.makedirs(out_dir, exist_ok=True)
    out = os.path.join(out_dir, "cargo_force.png")
    tmp = out + f".tmp-{os.getpid()}.png"
    fig.savefig(tmp, dpi=120)
    plt.close(fig)
    os.replace(tmp, out)
    return out


def main(argv):
    if len(argv) < 2 or argv[1] in ("-h", "--help"):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    failed = 0
    for run_dir in argv[1:]:
        try:
            print(plot_run(run_dir))
        except PlotError as e:
            print(f"plot_cargo.py: error: {e}", file=sys.stderr)
            failed += 1
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
