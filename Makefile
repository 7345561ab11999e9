# SESN workspace. On a fresh machine `make demo` and `make test` are the only commands a user types:
# both depend on `setup`, which builds .venv, the ROS 2 interfaces and the nodes once, then skips.
SHELL := /bin/bash
VENV ?= .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.sesn-stamp

ROS_PKGS := sesn_msgs sesn_bringup sesn_sim sesn_policy sesn_curriculum
ROS_INPUTS := colcon.meta $(wildcard sesn_msgs/CMakeLists.txt sesn_msgs/package.xml sesn_msgs/msg/*.msg \
	sesn_msgs/srv/*.srv sesn_msgs/action/*.action $(foreach p,sesn_bringup sesn_sim sesn_policy sesn_curriculum,$(p)/package.xml $(p)/setup.py \
	$(p)/setup.cfg $(p)/config/*.yaml))

# Keep DDS traffic on this machine; each run gets its own domain unless one is given.
export ROS_AUTOMATIC_DISCOVERY_RANGE := LOCALHOST
export ROS_DOMAIN_ID ?= $(shell echo $$(( $$$$ % 100 + 101 )))
export AMENT_PREFIX_PATH := $(abspath $(VENV))

.PHONY: setup test lint typecheck pytest demo bench bench-graph soak clean lock help

help:
	@echo "make demo   - set up (once) and run the demo: shipped policy, difficult map, bag, metrics"
	@echo "make test   - set up (once) and run ruff, mypy and pytest (what CI runs)"
	@echo "make setup  - only the set-up; make bench / bench-graph - benchmarks; make clean"
	@echo "make soak   - 30 min of the stack under load: steps/s and memory per node (not in CI)"

setup: $(STAMP)/deps $(STAMP)/ros $(STAMP)/core

$(STAMP)/deps: requirements/requirements.txt requirements/constraints.txt scripts/setup.sh
	bash scripts/setup.sh deps
	@mkdir -p $(STAMP) && touch $@

$(STAMP)/ros: $(STAMP)/deps $(ROS_INPUTS)
	bash scripts/setup.sh ros
	@touch $@

$(STAMP)/core: $(STAMP)/deps pyproject.toml
	bash scripts/setup.sh core
	@touch $@

test: setup lint typecheck pytest

lint: setup
	$(VENV)/bin/ruff check src tests sesn_bringup sesn_sim sesn_policy sesn_curriculum

typecheck: setup
	$(VENV)/bin/mypy

pytest: setup
	$(PY) -m pytest -q --timeout=300 $(PYTEST_ARGS)

demo: setup
	$(VENV)/bin/sesn demo --out out/demo

bench: setup
	$(VENV)/bin/sesn bench sim

# lockstep graph throughput and policy-node latency (sim + policy nodes, shipped weights)
bench-graph: setup
	$(VENV)/lib/sesn_sim/graph_bench

# 30 minutes of the whole stack as processes, steps/s and memory per node over time (not in CI)
soak: setup
	$(PY) -m sesn_bringup.soak --minutes $(or $(MINUTES),30)

# Re-pin every package from the current venv (after a deliberate upgrade).
lock: setup
	( echo "# Lock file: every package the venv holds, pinned. Regenerate with 'make lock'."; \
	  $(PY) -m pip freeze --exclude-editable --all | grep -v -E '^(pip|sesn|sesn_msgs)[= ]' \
	  | sed 's/^torch==2.13.0+cpu$$/torch==2.13.0/' ) > requirements/constraints.txt

clean:
	rm -rf $(VENV) build install log out
