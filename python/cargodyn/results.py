"""A finished run folder read into NumPy arrays: its time series with their units, its summary, and
the derived figures a study tabulates (docs/python.md)."""
import json
import math
import os
import re

import numpy as np


def _read_csv(path):
    """cargodyn's CSV ("name [unit]" or "name[unit]" per column, then numbers) as
    ({name: array}, {name: unit})."""
    with open(path) as f:
        header = f.readline().rstrip("\n").split(",")
    names, units = [], {}
    for cell in header:
        m = re.fullmatch(r"(.*?)\s*\[(.*)\]", cell)
        name, unit = (m.group(1), m.group(2)) if m else (cell, "")
        names.append(name)
        units[name] = unit
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {n: data[:, k] for k, n in enumerate(names)}, units


class Result:
    """One run folder: `timeseries` and `units` (timeseries.csv), `summary` (summary.json, a dict),
    `settle` and `cosim` (settle.json and cosim.json, dicts, empty where the run has none),
    `table(name)` for its other CSV files (cargo_wrench, ...), and `metrics()`, the numbers a study
    tabulates."""

    def __init__(self, path):
        self.path = os.path.abspath(path)
        if not os.path.isfile(os.path.join(self.path, "summary.json")):
            raise FileNotFoundError(f"{path}: not a finished run folder (no summary.json)")
        with open(os.path.join(self.path, "summary.json")) as f:
            self.summary = json.load(f)
        self.settle = self._optional_json("settle.json")
        self.cosim = self._optional_json("cosim.json")
        self._tables = {}

    def _optional_json(self, name):
        file = os.path.join(self.path, name)
        if not os.path.isfile(file):
            return {}
        with open(file) as f:
            return json.load(f)

    def table(self, name):
        """({column: array}, {column: unit}) of NAME.csv in the run folder."""
        if name not in self._tables:
            file = os.path.join(self.path, name + ".csv")
            if not os.path.isfile(file):
                raise FileNotFoundError(f"{self.path}: no {name}.csv")
            self._tables[name] = _read_csv(file)
        return self._tables[name]

    @property
    def timeseries(self):
        return self.table("timeseries")[0]

    @property
    def units(self):
        return self.table("timeseries")[1]

    def figures(self):
        """The run's own figures (figures/*.png), relative to its folder."""
        folder = os.path.join(self.path, "figures")
        if not os.path.isdir(folder):
            return []
        return sorted("figures/" + f for f in os.listdir(folder) if f.endswith(".png"))

    def metrics(self):
        """Every number of summary.json (nested ones as "peak_load_transfer_ratio.rear"; true/false
        as 1/0; provenance left out), those of settle.json and cosim.json as "settle.NAME" and
        "cosim.NAME" (settle.solid_fraction, cosim.wall_time_s, cosim.particles), and for a vehicle
        run the derived min_rear_fz_ratio (the smallest rear wheel load over its static value) and
        rear_locked (1 when a rear wheel locked)."""
        out = {}

        def walk(prefix, value):
            if isinstance(value, dict):
                for k, v in value.items():
                    walk(f"{prefix}.{k}" if prefix else k, v)
            elif isinstance(value, bool):
                out[prefix] = 1.0 if value else 0.0
            elif isinstance(value, (int, float)):
                out[prefix] = float(value)

        walk("", {k: v for k, v in self.summary.items() if k != "provenance"})
        walk("settle", {k: v for k, v in self.settle.items() if k not in ("inertia_about_cog_kg_m2", "cog_m")})
        walk("cosim", self.cosim)
        series = self.timeseries
        rear = [series[c] for c in ("rear_left_fz_norm", "rear_right_fz_norm") if c in series]
        if rear:
            out["min_rear_fz_ratio"] = float(min(np.min(c) for c in rear))
        locks = self.summary.get("first_wheel_lock_time_s")
        if isinstance(locks, dict):
            out["rear_locked"] = 1.0 if any(v is not None for k, v in locks.items() if k.startswith("rear")) else 0.0
        return {k: v for k, v in out.items() if not (isinstance(v, float) and math.isnan(v))}


def read_result(path):
    """The run folder `path` as a Result."""
    return Result(path)
