"""cargodyn from Python: scenarios, runs, their results, and studies (docs/python.md, docs/studies.md).

    import cargodyn
    s = cargodyn.load("scenarios/demo_braking_lc3.toml")
    s.set("cargo.fill_fraction", 0.6)        # validated by the scenario loader, as the TOML is
    s.run("results/fill60", threads=2)        # releases the GIL; Ctrl-C stops it, leaving nothing
    r = cargodyn.read_result("results/fill60")
    r.timeseries["time"], r.units["time"], r.summary["stopping_distance_m"]
"""
import os

from ._core import (Error, GeometryError, IoError, ProtocolError, Scenario, ScenarioError,
                    SimulationError, version)
from .results import Result, read_result


def load(source, file=None):
    """A scenario from a TOML file, or from nested dicts (then `file` names it and anchors its
    relative paths; default: scenario.toml in the current folder)."""
    if isinstance(source, dict):
        return Scenario.from_dict(source, os.path.abspath(file or "scenario.toml"))
    return Scenario.load(os.fspath(source))


__all__ = ["Error", "GeometryError", "IoError", "ProtocolError", "Result", "Scenario", "ScenarioError",
           "SimulationError", "load", "read_result", "version"]
