# tirecasadi: every target that needs the venv depends on setup, so on a fresh
# machine `make demo` and `make test` do all set-up (venv, install, compile).
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
LIB := tirecasadi/_lib/libtirecasadi.so
GEN_C := generated/tirecasadi_ring.c generated/tirecasadi_coupled.c generated/tirecasadi_dims.h tirecasadi/csrc/tirecasadi.c tirecasadi/csrc/tirecasadi.h

.PHONY: setup test demo regenerate figures calibrate clean

setup: $(VENV)/.installed $(LIB)

$(VENV)/.installed: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e ".[test]"
	touch $@

$(LIB): $(GEN_C) $(VENV)/.installed
	$(PY) -m tirecasadi.compiled build

test: setup
	$(PY) -m pytest -q

demo: setup
	$(PY) -m tirecasadi.demo
	$(VENV)/bin/tirecasadi figures --out docs/figures

figures: setup
	$(VENV)/bin/tirecasadi figures --out docs/figures

calibrate: setup
	$(PY) -m tirecasadi.calibration

regenerate: setup
	$(PY) -m derive.generate
	$(PY) -m tirecasadi.compiled build

clean:
	rm -rf $(VENV) tirecasadi/_lib build *.egg-info
