# The workspace's entry points. Each target installs what it needs first (idempotent).
SHELL := /bin/bash
SCENARIO ?= default
LAPS ?= 1
PYTEST_ARGS ?=

.PHONY: all bootstrap build sim sim-oracle test bench sweep lint screenshot clean

all: build

bootstrap:
	@mkdir -p logs
	@bash tools/bootstrap.sh

build: bootstrap
	@bash tools/build.sh

# the whole stack in closed loop, headless, as fast as the machine keeps its rates; prints the metrics
RTF ?= 2.0
sim: build
	@bash tools/run.sh rosrun carolo_eval run_scenario $(SCENARIO) --laps $(LAPS) --rtf $(RTF) --out logs/sim

# the simulator with the ground-truth oracle driver: lap time, real-time factor, sensor rates
sim-oracle: build
	@bash tools/run.sh rosrun carolo_eval run_lap $(SCENARIO) --laps $(LAPS)

test: build
	@bash tools/run.sh python -m pytest $(PYTEST_ARGS)

bench: build
	@bash tools/run.sh python tools/bench.py

# the speed sweep (issue 14): SWEEP_LAPS laps per max speed and random course, table + bench-results/speed_sweep.json
SPEEDS ?= 0.7 0.9 1.1 1.2
SEEDS ?= 1-10
SWEEP_LAPS ?= 2
OBSTACLES ?= right
COURSE_OPTIONS ?=
# SWEEP_OUT=dir keeps the runs there; RESUME=1 takes the runs already in it (same laps) as they are;
# SWEEP_RESULT=name writes bench-results/<name>.json
SWEEP_OUT ?=
RESUME ?=
SWEEP_RESULT ?= speed_sweep
sweep: build
	@bash tools/run.sh rosrun carolo_eval speed_sweep --speeds $(SPEEDS) --seeds $(SEEDS) --obstacles $(OBSTACLES) --laps $(SWEEP_LAPS) --course-options="$(COURSE_OPTIONS)" --result $(SWEEP_RESULT) $(if $(SWEEP_OUT),--out $(SWEEP_OUT)) $(if $(RESUME),--resume)

lint: bootstrap
	@bash tools/run.sh ruff check src tests tools

screenshot: build
	@bash tools/run.sh rosrun carolo_eval screenshot $(SCENARIO) --out logs/screenshot.png

clean:
	rm -rf build devel logs
