#!/usr/bin/python3
"""What a boundary particle costs against a fluid particle, from finished SPH runs (issue 17).

Usage: bench/sph_boundary_cost.py RUN_DIR...

Reads each prescribed-motion liquid run's summary.json (scenarios/slosh/, scenarios/fit/; a
vehicle run's has no stage shares): the particle counts, the steps, the wall time and the share
of each SPH stage. The
boundary particles' work is the `wall_forces` stage (their pressure extrapolation, the
fluid-boundary pair terms and the penalty backstop behind them); the rest of the SPH step is the
fluid's. Prints, per run, microseconds per fluid particle-step of the fluid stages, per boundary
particle-step of the wall stage, and their ratio (issue 17 asks for at most 1/4). The figures
are as loaded as the machine was when the run ran: compare ratios, and take times alone.
"""
import json
import sys
from pathlib import Path


def cost(run: Path) -> dict:
    s = json.loads((run / "summary.json").read_text())
    missing = [k for k in ("particles", "boundary_particles", "steps", "wall_time_s", "stage_shares") if k not in s]
    if missing:
        sys.exit(f"sph_boundary_cost: {run}/summary.json has no {', '.join(missing)}: not a prescribed-motion liquid run")
    shares = s["stage_shares"]
    wall = shares["wall_forces"] * s["wall_time_s"]
    fluid = (1.0 - shares["wall_forces"]) * s["wall_time_s"]
    per_fluid = 1e6 * fluid / (s["particles"] * s["steps"])
    per_boundary = 1e6 * wall / (s["boundary_particles"] * s["steps"])
    return {"run": run.name, "fluid": s["particles"], "boundary": s["boundary_particles"],
            "threads": s.get("threads", "?"), "per_fluid_us": per_fluid,
            "per_boundary_us": per_boundary, "ratio": per_boundary / per_fluid}


def main() -> None:
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    print("| run | fluid | boundary | threads | µs per fluid particle-step (fluid stages) | "
          "µs per boundary particle-step (wall stage) | boundary / fluid |")
    print("|---|---|---|---|---|---|---|")
    for d in sys.argv[1:]:
        r = cost(Path(d))
        print(f"| {r['run']} | {r['fluid']:,} | {r['boundary']:,} | {r['threads']} | "
              f"{r['per_fluid_us']:.3f} | {r['per_boundary_us']:.3f} | {r['ratio']:.2f} |")


if __name__ == "__main__":
    main()
