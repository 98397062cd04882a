# cargodyn: the two commands a user needs are `make demo` and `make test`.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: all deps configure build demo test bench validate clean

all: build

deps:
	@bash scripts/install-deps

configure: deps
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS) >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

demo: build
	@rm -rf results/demo
	$(BUILD)/cargodyn run scenarios/demo_braking_granular.toml -o results/demo
	@echo "demo results in results/demo (timeseries.csv, summary.json, figures/, particles/)"

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -LE validate_long

bench: build
	@bash bench/run_benchmarks.sh $(BUILD)

validate: build
	@cd $(BUILD) && ctest --output-on-failure -L validate_long

clean:
	@rm -rf $(BUILD)
