# glider: the pipeline as make targets. Everything runs in the project's own virtual environment.
PYTHON3 ?= python3
VENV    := .venv
PY      := $(VENV)/bin/python
STAMP   := $(VENV)/.installed-stamp
DSTAMP  := $(VENV)/.derive-stamp
OUT     ?= results

.PHONY: all setup generate check-generated lint pytest test run bench bench-embedded bench-campaign clean

all: test

# A fresh venv with the package (compiled from generated/), the dev tools and the optional Dask
# extra (tested too); rebuilt when the generated C, the build script or the dependencies change.
$(STAMP): pyproject.toml setup.py generated/manifest.json $(wildcard generated/*.c)
	test -x $(PY) || $(PYTHON3) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e ".[dev,netcdf,cluster]"
	touch $@

# The generator alone needs only CasADi (pyproject's `derive` extra): a venv with just that, so
# that generating or checking generated/ does not wait for the package's compilation.
$(DSTAMP): pyproject.toml
	test -x $(PY) || $(PYTHON3) -m venv $(VENV)
	$(PY) -m pip install --quiet $$(sed -n 's/^derive = \["\(.*\)"\]$$/\1/p' pyproject.toml)
	touch $@

setup: $(STAMP)

generate: $(DSTAMP)
	$(PY) -m derive.generate generated

check-generated: $(DSTAMP)
	@tmp=$$(mktemp -d) && $(PY) -m derive.generate $$tmp >/dev/null && \
	  if diff -r generated $$tmp >/dev/null; then echo "generated/ is up to date"; rm -rf $$tmp; \
	  else diff -r generated $$tmp | head -n 20; rm -rf $$tmp; \
	       echo "generated/ is stale: run 'make generate' and commit"; exit 1; fi

lint: $(STAMP)
	$(VENV)/bin/ruff check .

# Two pytest workers (pytest-xdist): the suite in about 60 % of one process's time on 2 cores.
pytest: $(STAMP)
	$(PY) -m pytest -n 2

# The README's test command.
test: lint check-generated pytest

# The README's main command.
run: $(STAMP)
	$(VENV)/bin/glider run --out $(OUT)
	$(VENV)/bin/glider vehicles --out $(OUT)/vehicles
	$(VENV)/bin/glider mission lake-survey --out $(OUT)/missions/lake-survey
	$(VENV)/bin/glider mission lake-survey-shear --out $(OUT)/missions/lake-survey-shear
	$(VENV)/bin/glider mission lake-survey --out $(OUT)/missions/surfacing --compare at_waypoints \
	  every_yos=4+at_waypoints every_yos=8+at_waypoints every_seconds=1800+at_waypoints \
	  every_yos=2+at_waypoints

bench: $(STAMP) bench-embedded
	PYTHONPATH=. $(PY) benchmarks/bench.py --json $(OUT)/bench.json > $(OUT)/bench.txt.part
	mv $(OUT)/bench.txt.part $(OUT)/bench.txt && cat $(OUT)/bench.txt

# The exported C library (glider export c): host timings, Cortex-M4F sizes and instruction counts
# (where gcc-arm-none-eabi and qemu-system-arm exist), float32 in the loop.
bench-embedded: $(STAMP)
	PYTHONPATH=. $(PY) benchmarks/embedded.py --json $(OUT)/embedded.json

# A 10^5-rollout campaign on threads and on a LocalCluster, then killed and resumed (~45 min).
bench-campaign: $(STAMP)
	PYTHONPATH=. $(PY) benchmarks/campaign.py --json $(OUT)/bench_campaign.json

clean:
	rm -rf build glider/*.so *.egg-info .pytest_cache .ruff_cache
