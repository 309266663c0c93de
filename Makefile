# The workspace's entry points. Each target installs what it needs first (idempotent).
SHELL := /bin/bash
SCENARIO ?= default
LAPS ?= 1
PYTEST_ARGS ?=

.PHONY: all bootstrap build sim test bench lint screenshot clean

all: build

bootstrap:
	@mkdir -p logs
	@bash tools/bootstrap.sh

build: bootstrap
	@bash tools/build.sh

sim: build
	@bash tools/run.sh rosrun carolo_bringup run_lap $(SCENARIO) --laps $(LAPS)

test: build
	@bash tools/run.sh python -m pytest $(PYTEST_ARGS)

bench: build
	@bash tools/run.sh python tools/bench.py

lint: bootstrap
	@bash tools/run.sh ruff check src tests tools

screenshot: build
	@bash tools/run.sh rosrun carolo_bringup screenshot $(SCENARIO) --out logs/screenshot.png

clean:
	rm -rf build devel logs
