#!/usr/bin/env bash
# Runs every benchmark program of a build and prints its figures, then (when LIGGGHTS is there or
# Debian offers it) the peer case of shared/peer-bench interleaved with our DEM benchmark on the
# same case, so the two figures come from one run on one machine (docs/benchmarks.md).
#
# usage: bench/run_benchmarks.sh [BUILD_DIR]          (make bench calls it with $(BUILD))
# environment:
#   BENCH_REPEATS=3        rounds of the interleaved DEM comparison (the minimum is reported)
#   BENCH_SIZES="20 100"   DEM bed sizes in thousands of particles (20 and 100 exist)
#   BENCH_THREADS="1 2"    thread counts (OpenMP threads for ours, MPI ranks for LIGGGHTS)
#   BENCH_PEER=0           skip LIGGGHTS;  BENCH_OTHERS=0  skip the non-DEM benchmarks
#   BENCH_BASELINE=PATH    another dem_bench (an older build) run in the same rounds, for before
#                          and after figures from one run
#   PEER_BENCH_DIR=...     default: ../shared/peer-bench next to the repository
# The first DEM run of a size settles its bed and caches it in ~/.cache/cargodyn-bench (minutes
# for 100k); LIGGGHTS caches its own in ~/.cache/peer-liggghts.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/.." && pwd)
build=$(cd "${1:-$repo/build}" && pwd)
repeats=${BENCH_REPEATS:-3}
sizes=${BENCH_SIZES:-20 100}
threads_list=${BENCH_THREADS:-1 2}
peer_dir=${PEER_BENCH_DIR:-$repo/../shared/peer-bench}
python=/usr/bin/python3
log=$(mktemp -d "${TMPDIR:-/tmp}/cargodyn-bench.XXXXXX")
results="$log/results.tsv"  # program, case, threads, figure, unit, load (1-min average)
: >"$results"

load_now() { cut -d' ' -f1 /proc/loadavg; }
record() { printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$@" >>"$results"; }

echo "== machine"
echo "cpu:      $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores"
echo "commit:   $(git -C "$repo" rev-parse --short HEAD 2>/dev/null || echo unknown)$(git -C "$repo" diff --quiet HEAD -- src bench 2>/dev/null || echo ' (+ uncommitted changes in src/ or bench/)')"
echo "compiler: $(sed -n 's/^CMAKE_CXX_COMPILER:FILEPATH=//p' "$build/CMakeCache.txt") ($(c++ -dumpfullversion 2>/dev/null || echo ?)), build type $(sed -n 's/^CMAKE_BUILD_TYPE:STRING=//p' "$build/CMakeCache.txt"), flags: $(sed -n 's/^CMAKE_CXX_FLAGS_RELEASE:STRING=//p' "$build/CMakeCache.txt") $(sed -n 's/^CMAKE_CXX_FLAGS:STRING=//p' "$build/CMakeCache.txt")"
echo "load:     $(uptime | sed 's/.*load average/load average/')"
echo "logs:     $log"

# one run of a DEM benchmark program: prints and records the best us per particle-step of its
# repetitions
run_dem() {  # size_k threads round [program label]
    local program=${4:-$build/bench/dem_bench} label=${5:-cargodyn}
    local out="$log/${label}_${1}k_${2}t_$3.json" load
    load=$(load_now)
    "$program" --benchmark_filter="settled_bed_benchmark/kparticles:$1/threads:$2/" \
        --benchmark_out="$out" --benchmark_out_format=json >"${out%.json}.txt" 2>&1 || {
        echo "$label dem_bench failed, see ${out%.json}.txt"; return 1; }
    "$python" - "$out" "$load" "$1" "$2" "$label" <<'EOF' | tee -a "$results.dem"
import json, sys
runs = [b for b in json.load(open(sys.argv[1]))["benchmarks"] if b.get("run_type") == "iteration"]
best = min(runs, key=lambda b: b["us_per_particle_step"])
shares = " ".join(f'{k[6:]} {100 * v:.0f}%' for k, v in best.items() if k.startswith("share_"))
print(f'{sys.argv[5]} {sys.argv[3]}k box-mesh threads={sys.argv[4]}: {best["us_per_particle_step"]:.4f} us '
      f'per particle-step (load {sys.argv[2]}; {best["contacts_per_particle"]:.2f} contacts per '
      f'particle; {shares})')
EOF
    record "$label" "${1}k" "$2" "$(tail -1 "$results.dem" | sed 's/.*: \([0-9.]*\) us.*/\1/')" \
        "us/particle-step" "$load"
}

# one run of the peer case; walls: prim (6 planes) or mesh (static 12-triangle STL box)
run_liggghts() {  # size_k walls ranks
    local load line
    load=$(load_now)
    line=$(bash "$peer_dir/liggghts.sh" "${1}k" "$2" "$3" 2>"$log/liggghts_$1_$2_$3.err") || {
        echo "liggghts ${1}k $2 np=$3 failed: $(tail -3 "$log/liggghts_$1_$2_$3.err")"; return 1; }
    echo "$line (load $load)"
    record liggghts "${1}k-$2" "$3" "$(echo "$line" | sed 's/.*, \([0-9.]*\) us per.*/\1/')" \
        "us/particle-step" "$load"
}

# the peer: installed, or installable as a Debian package through scripts/install-deps
peer=0
if [ "${BENCH_PEER:-1}" != 0 ]; then
    if [ ! -f "$peer_dir/liggghts.sh" ]; then
        echo "== peer: no $peer_dir/liggghts.sh; LIGGGHTS comparison skipped"
    else
        if ! command -v liggghts >/dev/null || ! command -v mpirun >/dev/null; then
            if apt-cache policy liggghts 2>/dev/null | grep -q 'Candidate: [0-9]'; then
                echo "== peer: installing the Debian packages liggghts and openmpi-bin"
                bash "$repo/scripts/install-deps" peer || true
            fi
        fi
        if command -v liggghts >/dev/null && command -v mpirun >/dev/null; then
            peer=1
        else
            echo "== peer: LIGGGHTS is not installed and Debian does not offer it here; skipped"
        fi
    fi
fi

# DEM: ours and LIGGGHTS on the same settled bed, interleaved round by round
if [ -x "$build/bench/dem_bench" ]; then
    echo "== DEM settled bed (shared/peer-bench case), $repeats rounds, interleaved"
    for round in $(seq 1 "$repeats"); do
        echo "-- round $round"
        for size in $sizes; do
            for t in $threads_list; do
                run_dem "$size" "$t" "$round" || true
                if [ -n "${BENCH_BASELINE:-}" ]; then
                    run_dem "$size" "$t" "$round" "$BENCH_BASELINE" baseline || true
                fi
                if [ "$peer" = 1 ]; then
                    run_liggghts "$size" mesh "$t" || true
                    run_liggghts "$size" prim "$t" || true
                fi
            done
        done
    done
    # where the step spends its time: the staged step (one loop per stage), 20k, one thread
    echo "== DEM stage profile (the staged reference step, 20k, 1 thread)"
    out="$log/stage_profile.json"
    "$build/bench/dem_bench" --benchmark_filter='stage_profile_benchmark' \
        --benchmark_out="$out" --benchmark_out_format=json >"${out%.json}.txt" 2>&1 &&
        "$python" - "$out" <<'EOF'
import json, sys
b = [b for b in json.load(open(sys.argv[1]))["benchmarks"] if b.get("run_type") == "iteration"][0]
print(f'staged step {b["us_per_particle_step"]:.4f} us per particle-step; ' +
      ", ".join(f'{k[6:]} {100 * v:.1f}%' for k, v in b.items() if k.startswith("share_")))
EOF
else
    echo "== no $build/bench/dem_bench (build the target dem_bench)"
fi

# the other benchmark programs, each with its own defaults
if [ "${BENCH_OTHERS:-1}" != 0 ]; then
    for program in "$build"/bench/*_bench "$build"/bench/*_benchmark "$build"/*_benchmark; do
        [ -x "$program" ] || continue
        [ "$(basename "$program")" = dem_bench ] && continue
        echo "== $(basename "$program") (load $(load_now))"
        "$program" 2>&1 | grep -v '^\*\*\*WARNING\*\*\* Library was built as DEBUG' || true
    done
fi

# best figure per program, case and thread count, with the load it was measured under
if [ -s "$results" ]; then
    echo "== summary: best of $repeats rounds (load = 1-min load average when that run started)"
    "$python" - "$results" <<'EOF'
import collections, sys
rows = collections.defaultdict(list)
for line in open(sys.argv[1]):
    program, case, threads, figure, unit, load = line.rstrip("\n").split("\t")
    try:
        rows[(case.split("-")[0], program, case, int(threads))].append((float(figure), load))
    except ValueError:
        pass
print(f'{"program":10} {"case":12} {"threads":>7} {"best":>8} {"median":>8}  {"unit":18} load at best')
for (size, program, case, threads), values in sorted(rows.items()):
    values.sort()
    median = values[len(values) // 2][0]
    print(f'{program:10} {case:12} {threads:7d} {values[0][0]:8.4f} {median:8.4f}  us/particle-step   {values[0][1]}')
EOF
fi
