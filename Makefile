# Two commands for a fresh machine with Python 3.11:
#   make cell   set up .venv from the pinned requirements, install the five packages, run the cell
#   make test   same set-up, then the linter and the whole test suite
#   make lint   ruff check and ruff format --check over the whole tree (pyproject.toml)
PYTHON ?= python3.11
VENV := .venv
PY := $(VENV)/bin/python
PKGS := src/needle_model src/needle_controller src/stereo_tracker src/viper_driver src/sim_phantom
STAMP := $(VENV)/.installed

.PHONY: cell demo test lint setup warm bench clean

$(VENV)/bin/python:
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install --quiet --upgrade pip

$(STAMP): requirements.txt $(VENV)/bin/python $(foreach p,$(PKGS),$(p)/setup.py $(p)/package.xml)
	$(VENV)/bin/pip install --quiet -r requirements.txt
	$(VENV)/bin/pip install --quiet --no-deps $(foreach p,$(PKGS),-e $(p))
	touch $(STAMP)

# the numba kernels compiled once (about 30 s the first time, then cached beside
# kernels.py; about 1 s to check), so no node stalls its first frame on the compile
warm: $(STAMP)
	$(PY) -m needle_model.warmup
	$(PY) -m needle_controller.warmup
	$(PY) -m sim_phantom.warmup
	$(PY) -m stereo_tracker.warmup

setup: warm

cell: warm
	$(PY) scripts/start_cell.py --scene config/scenes/paper_shifted.yaml

demo: warm
	$(VENV)/bin/needle_demo

lint: $(STAMP)
	$(VENV)/bin/ruff check .
	$(VENV)/bin/ruff format --check .

test: warm lint
	$(PY) -m pytest -q test

bench: $(STAMP)
	$(PY) scripts/bench_model.py --json bench_model.json

clean:
	rm -rf $(VENV) build install log
