# tirecasadi: every target that needs the venv depends on setup, so on a fresh
# machine `make demo` and `make test` do all set-up (venv, install, compile).
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
LIB := tirecasadi/_lib/libtirecasadi.so
GEN_C := $(wildcard generated/*.c generated/*.h tirecasadi/csrc/*.c tirecasadi/csrc/*.h)

.PHONY: setup test demo regenerate figures calibrate bench bench-tires fuzz fmu embed-example wheel clean

setup: $(VENV)/.installed $(LIB)

$(VENV)/.installed: pyproject.toml setup.py
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e ".[test,fe,dask]"
	touch $@

$(LIB): $(GEN_C) $(VENV)/.installed
	$(PY) -c "import sys, tirecasadi.compiled as c; sys.exit(c.main(['build']))"

test: setup
	$(PY) -m pytest -q

demo: setup
	$(PY) -m tirecasadi.demo
	$(VENV)/bin/tirecasadi figures --out docs/figures

figures: setup
	$(VENV)/bin/tirecasadi figures --out docs/figures

# A C program using only tirecasadi.h and the generated C (linked as the library that
# make setup compiled from them): no Python, no CasADi runtime.
embed-example: setup
	mkdir -p build
	cc -O2 -Wall -Igenerated -Itirecasadi/csrc examples/embed_c/main.c -Ltirecasadi/_lib -ltirecasadi \
	  -Wl,-rpath,$(CURDIR)/tirecasadi/_lib -lm -o build/embed_example
	./build/embed_example

bench: setup
	$(PY) bench/run.py

# many tires (tc.solve_many_tires): a ring table's build per tire, a batch per tire, a 2-worker Dask
# cluster's wall time, task overhead and memory; bench/many_tires.json (docs/many_tires.md)
bench-tires: setup
	$(PY) bench/many_tires.py

# An FMI 2.0 FMU (co-simulation and model exchange) of the compiled solver (Linux x86-64; docs/fmu.md)
fmu: setup
	mkdir -p build
	$(VENV)/bin/tirecasadi fmu --out build/tirecasadi.fmu

# The wheel to publish: pip wheel builds it (setup.py compiles the library with _build.py's glibc
# floor), auditwheel repair retags it manylinux_2_17 (it refuses if a binary needs a newer glibc)
# into dist/, and auditwheel show prints the verdict.  build/lib is cleared first (no stale files).
WHEEL_PLAT ?= manylinux_2_17_x86_64
wheel: setup
	rm -rf build/lib build/bdist.* build/wheel dist/tirecasadi-*.whl
	$(PY) -m pip wheel . --no-deps --no-build-isolation -q -w build/wheel
	PATH="$(CURDIR)/$(VENV)/bin:$$PATH" $(VENV)/bin/auditwheel repair --plat $(WHEEL_PLAT) -w dist build/wheel/tirecasadi-*.whl
	$(VENV)/bin/auditwheel show dist/tirecasadi-*.whl

fuzz: setup
	$(PY) bench/fuzz.py 100000

calibrate: setup
	$(PY) -m tirecasadi.calibration

# Rewrites generated/ (about 45 s, including the default tire's ring tables, built by a
# temporary library compiled from the freshly generated C); the library is rebuilt from
# it by the next target that needs it (its rule depends on the generated C).
regenerate: setup
	$(PY) -m derive.generate

clean:
	rm -rf $(VENV) tirecasadi/_lib build dist *.egg-info
