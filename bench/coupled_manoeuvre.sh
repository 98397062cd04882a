#!/bin/bash
# Wall time of coupled manoeuvres (truck + granular cargo, in process) and its shares in the
# vehicle, the cargo and the coupling, from each run's cosim.json. The settled state is taken from
# the cache (settling is not timed); the first run of a scenario settles and caches it untimed.
# Usage: bench/coupled_manoeuvre.sh [BUILD_DIR] [SCENARIO...]
set -euo pipefail
build=${1:-build}
shift || true
scenarios=("$@")
[ ${#scenarios[@]} -gt 0 ] || scenarios=(scenarios/lane_change_17_5_box1_granular.toml scenarios/braking_lc3_box1_granular.toml)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '%-34s %9s %9s %8s %9s %8s %8s %8s %12s\n' scenario particles simulated wall "x real" vehicle cargo coupling "us/part-step"
for s in "${scenarios[@]}"; do
    name=$(basename "$s" .toml)
    "$build/cargodyn" -q settle "$s" -o "$work/$name.settle"  # fills the cache if needed
    "$build/cargodyn" -q run "$s" -o "$work/$name"
    /usr/bin/python3 - "$work/$name" "$name" <<'PY'
import json, sys
c = json.load(open(sys.argv[1] + "/cosim.json"))
s = json.load(open(sys.argv[1] + "/settle.json"))
wall, sim = c["wall_time_s"], c["simulated_time_s"]
# a cargo without particles or a step of its own (rigid, reduced) has no particle-step
per_step = "%12.4f" % (1e6 * c["cargo_time_s"] / (sim / s["time_step_s"] * c["particles"])) if c["particles"] and "time_step_s" in s else "%12s" % "-"
print("%-34s %9d %8.2fs %7.3fs %9.3f %7.1f%% %7.1f%% %7.2f%% %s" % (
    sys.argv[2], c["particles"], sim, wall, sim / wall,
    100 * c["vehicle_and_output_time_s"] / wall, 100 * c["cargo_time_s"] / wall,
    100 * c["coupling_time_s"] / wall, per_step))
PY
done
