# cargodyn: the two commands a user needs are `make demo` and `make test`.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: all deps configure build install demo test bench validate validation-table paper rollover reduced studies converge slosh clean

all: build

deps:
	@bash scripts/install-deps

configure: deps
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS) >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# the program, the FMU binaries, the figure scripts and the Python package under PREFIX (default
# /usr/local, where Debian's python3 finds the package: docs/python.md)
PREFIX ?= /usr/local
install: build
	@cmake --install $(BUILD) --prefix $(PREFIX)

# The demo: a truck braking at load case 3 with sloshing granulate, then with its rigid twin, and
# the two overlaid (results/demo_compare/braking.png).
demo: build
	@rm -rf results/demo results/demo_rigid results/demo_compare
	$(BUILD)/cargodyn run scenarios/demo_braking_lc3.toml -o results/demo
	$(BUILD)/cargodyn run scenarios/demo_braking_lc3_rigid.toml -o results/demo_rigid
	$(BUILD)/cargodyn compare results/demo results/demo_rigid -o results/demo_compare
	@echo "demo results in results/demo (timeseries.csv, summary.json, cargo_wrench.csv, figures/, particles.pvd),"
	@echo "results/demo_rigid and the comparison in results/demo_compare (braking.png, summary.md)"

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -LE validate_long

bench: build
	@bash bench/run_benchmarks.sh $(BUILD)

validate: build
	@cd $(BUILD) && ctest --output-on-failure -L validate_long

# docs/validation.md's "measured" column and its "Measured on" paragraph, from a run of the
# validation tests at this commit (several minutes on one thread; add the *Long suites with
# make validation-table VALIDATION_TABLE_FLAGS=--long).
validation-table: build
	@/usr/bin/python3 scripts/validation-table --build $(BUILD) $(VALIDATION_TABLE_FLAGS)

# The paper's manoeuvres, granular and rigid, with their comparisons (docs/results.md).
paper: build
	@bash scripts/run-paper-scenarios $(BUILD)

# the rollover study of docs/results.md: the tilt tables of scenarios/rollover/ into
# results/rollover/ (1-2 hours on two cores; ROLLOVER=circle_* for the steady circles)
rollover: build
	@bash scripts/run-rollover-study $(BUILD) "$(or $(ROLLOVER),tilt_*)"

# The reduced cargo models against the particle runs (docs/results.md, issue 15); REFIT=1 also
# reruns the fit runs of scenarios/fit/ and refits models/reduced/
reduced: build
	@bash scripts/run-reduced-comparison $(BUILD) $(if $(REFIT),--refit)

# the quick studies of docs/results.md ("Studies"): studies/quick/ into results/studies/ (minutes);
# STUDY=studies/braking_fill_level.toml runs one of the particle studies (hours)
studies: build
	@for f in $(or $(STUDY),studies/quick/*.toml); do \
	  $(BUILD)/cargodyn study $$f -o results/studies/$$(basename $$f .toml) --workers $(JOBS) || exit 1; done

# Issue 17's convergence and softening studies (docs/results.md, "How sure are these numbers?"):
# braking LC3 and the 17.5 m/s lane change with granulate at sphere radius 5, 3.5 and 2.5 cm and
# at Young's modulus 2e7 and 2e8 Pa (about 1.5 hours on two cores), and with water at SPH spacing
# 0.1, 0.07 and 0.05 m (several hours, most of it at 0.05 m)
converge: build
	@for f in studies/softening_braking.toml studies/softening_lane_change.toml \
	          studies/converge_granular_braking.toml studies/converge_granular_lane_change.toml \
	          studies/converge_liquid_lane_change.toml studies/converge_liquid_braking.toml; do \
	  $(BUILD)/cargodyn study $$f -o results/studies/$$(basename $$f .toml) --workers $(JOBS) || exit 1; done

# Issue 17's sloshing free decay (docs/results.md, "Sloshing: frequency and damping"): the first
# mode along and across the cube and across the cylinder at SPH spacings 0.1, 0.07 and 0.05 m,
# fitted into results/slosh/ (hours on two cores, most of it at 0.05 m)
slosh: build
	@for f in studies/slosh_decay_*.toml; do \
	  $(BUILD)/cargodyn study $$f -o results/studies/$$(basename $$f .toml) --workers $(JOBS) || exit 1; done
	@/usr/bin/python3 scripts/slosh-decay --cargodyn $(BUILD)/cargodyn -o results/slosh results/studies/slosh_decay_*

clean:
	@rm -rf $(BUILD)
