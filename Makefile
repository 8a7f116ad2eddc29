# Two entry points (README): `make` rebuilds every figure, table and the report;
# `make test` runs the test suite. Both create .venv from the lock file first.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
CORES ?= 2
export SOURCE_DATE_EPOCH ?= 1700000000
export PYTHONHASHSEED := 0
export MPLBACKEND := Agg
# The matrices are small (<= 24 states) and Snakemake runs jobs side by side:
# threaded BLAS only adds contention (a 24x24 expm runs 5x slower with it).
export OPENBLAS_NUM_THREADS := 1
export OMP_NUM_THREADS := 1
export MKL_NUM_THREADS := 1

.PHONY: all test bench repro lock clean

all: $(STAMP)
	$(BIN)/snakemake -c$(CORES) --workflow-profile workflow/profiles/default

$(STAMP): requirements.lock pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -r requirements.lock
	$(BIN)/python -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	touch $(STAMP)

test: $(STAMP)
	$(BIN)/python -m pytest -q

# Timings go to data/derived/benchmarks/ and, as the snapshot the report quotes,
# to report/benchmarks/ (commit it to update the report's numbers).
bench: $(STAMP)
	$(BIN)/python -m halfcar.bench
	mkdir -p report/benchmarks && cp data/derived/benchmarks/*.json report/benchmarks/

repro: $(STAMP)
	$(BIN)/python tests/repro.py

lock:
	rm -rf /tmp/halfcar-lock && $(PYTHON) -m venv /tmp/halfcar-lock
	/tmp/halfcar-lock/bin/pip install --quiet -e '.[test]'
	{ echo "# Exact versions of every package the build and the tests use (Python 3.11)."; \
	  echo "# Regenerate with: make lock"; echo "setuptools==80.9.0"; echo "wheel==0.45.1"; \
	  /tmp/halfcar-lock/bin/pip freeze --exclude-editable | grep -v '^-e'; } > requirements.lock

clean:
	rm -rf data/derived .snakemake figures/*.png figures/*.pdf report/tables report/report.* report/snakemake-report.html
