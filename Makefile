# Two entry points (README): `make` rebuilds every figure, table and the report;
# `make test` runs the test suite. Both create .venv from the lock file first.
# `make help` lists every target.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
# The Python the lock file was made for (requirements.lock's header); other versions lack its wheels.
NEEDED_PYTHON := 3.11
CORES ?= 2
SLURM_VENV := .venv-slurm
export SOURCE_DATE_EPOCH ?= 1700000000
export PYTHONHASHSEED := 0
export MPLBACKEND := Agg
# The matrices are small (<= 30 states) and Snakemake runs jobs side by side:
# threaded BLAS only adds contention (a 24x24 expm runs 5x slower with it).
export OPENBLAS_NUM_THREADS := 1
export OMP_NUM_THREADS := 1
export MKL_NUM_THREADS := 1

.PHONY: all all-step help venv run run-step rebuild rebuild-step test test-slurm bench bench-snapshot repro study diagnosis fronts lock \
	docs clean clean-runs distclean check-python FORCE

# The pipeline's steps (all, run, rebuild) end in one line of their own when they fail, and in one line on Ctrl-C:
# make adds "make: *** [...] Error 1" to any failing command, so each step runs as a command whose failure make
# ignores (silently: .SILENT) and leaves its status and message in STEP_STATUS, a file of this make process's own
# (halfcar.glue.step); the target then stops make with that message as its only line. On Ctrl-C make stops at once,
# and the step has said its line.
.SILENT:
STEP_STATUS := .snakemake/halfcar/make-$(shell echo $$PPID).status
step_result = $(eval _status := $(file <$(STEP_STATUS)))$(if $(_status),$(shell rm -f $(STEP_STATUS)))$(if $(filter-out 0,$(firstword \
	$(_status))),$(error $(wordlist 2,$(words $(_status)),$(_status))))
# Shorter output than plain snakemake (each rule's message, no reasons; a failing job's log): printing only.
SNAKEMAKE = $(BIN)/python -m halfcar.glue.step $(BIN)/snakemake -c$(CORES) --quiet host reason --show-failed-logs

all: all-step ## build everything: figures/, report/tables/, report/report.md (+ .tex, .pdf)
	$(call step_result)
	echo "halfcar: the report is report/report.md$$(test -f report/report.pdf && echo ' and report/report.pdf')"
all-step: $(STAMP)
	-$(SNAKEMAKE)
all-step run-step rebuild-step: export HALFCAR_MAKE_STATUS := $(abspath $(STEP_STATUS))

rebuild: rebuild-step ## build everything again from scratch, whatever is up to date (snakemake --forceall)
	$(call step_result)
	echo "halfcar: rebuilt every output; the report is report/report.md$$(test -f report/report.pdf && echo ' and report/report.pdf')"
rebuild-step: $(STAMP)
	-$(SNAKEMAKE) --forceall

venv: $(STAMP) ## create .venv from requirements.lock (every other target does it first); .venv/bin/halfcar is the command line

# A named run: your car (and road, weights, speed) into report/runs/<RUN>/, beside the paper's outputs.
#   make run VEHICLE=my_car.yaml RUN=my_car [ROAD=rough.yaml] [WEIGHTS=w.yaml] [SPEED=15]
# It is `.venv/bin/halfcar run` (Snakemake with the target `all` before --config), which checks
# the variables first and names them when it refuses one (RUN=, VEHICLE=, ROAD=, WEIGHTS=, SPEED=).
run: run-step ## a named run: make run VEHICLE=my_car.yaml RUN=my_car [ROAD=f] [WEIGHTS=f] [SPEED=v] -> report/runs/<RUN>/
	$(call step_result)
run-step: $(STAMP)
	-$(BIN)/halfcar run "$(VEHICLE)" --name "$(RUN)" --cores $(CORES) $(if $(ROAD),--road "$(ROAD)") $(if $(WEIGHTS),--weights "$(WEIGHTS)") $(if $(SPEED),--speed "$(SPEED)")

docs: $(STAMP) ## the API reference, docs/_build/html/index.html (Sphinx with numpydoc; a warning is an error)
	$(BIN)/sphinx-build -W --keep-going -q -b html docs docs/_build/html
	echo "halfcar: the API reference is docs/_build/html/index.html"

help: ## list the targets
	@grep -E '^[a-z-]+:.*## ' $(MAKEFILE_LIST) | sed 's/:.*## /\t/' | awk -F'\t' '{printf "  make %-15s %s\n", $$1, $$2}'

check-python:
	@$(PYTHON) -c 'import sys; v = "%d.%d" % sys.version_info[:2]; sys.exit(0 if v == "$(NEEDED_PYTHON)" else 1)' 2>/dev/null || { \
	  echo "halfcar: requirements.lock pins wheels for Python $(NEEDED_PYTHON); '$(PYTHON)' is $$($(PYTHON) --version 2>&1)." >&2; \
	  echo "         Install Python $(NEEDED_PYTHON) and run: make PYTHON=python$(NEEDED_PYTHON)" >&2; exit 1; }

# The stamp records the interpreter that built .venv: a .venv of another Python, or one
# left half-built (no stamp), is removed and built again.
PYVER := $(shell $(PYTHON) -c 'import sys; print(sys.version.split()[0])' 2>/dev/null)
# (check-python runs only when .venv is (re)built: each call of a pyenv shim costs 0.1 s of every `make`.)
$(STAMP): requirements.lock pyproject.toml $(if $(filter $(PYVER),$(shell cat $(STAMP) 2>/dev/null)),,FORCE)
	@$(MAKE) --no-print-directory check-python
	@want="$$($(PYTHON) -c 'import sys; print(sys.version.split()[0])')"; \
	 if [ -d $(VENV) ] && { [ ! -f $(STAMP) ] || [ "$$(cat $(STAMP) 2>/dev/null)" != "$$want" ] || \
	      [ "$$($(BIN)/python -c 'import sys; print(sys.version.split()[0])' 2>/dev/null)" != "$$want" ]; }; then \
	   echo "halfcar: rebuilding $(VENV) (made by another Python, or half-built)"; rm -rf $(VENV); fi
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	@echo "halfcar: installing requirements.lock into $(VENV) (about a minute the first time)"
	@$(BIN)/python -m pip install --quiet --disable-pip-version-check -r requirements.lock
	@$(BIN)/python -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	@$(PYTHON) -c 'import sys; print(sys.version.split()[0])' > $(STAMP)

test: $(STAMP) ## run the test suite (two pytest processes side by side: tests/support/run_tests.py)
	$(BIN)/python tests/support/run_tests.py

repro: $(STAMP) ## two clean builds: byte-identical outputs, and the tables against the golden values
	$(BIN)/python tests/support/repro.py

bench: $(STAMP) ## benchmarks (engine, sweeps, pipeline, study throughput), written under data/derived/benchmarks/
	$(BIN)/python tests/support/bench.py

bench-snapshot: ## copy the last `make bench` into report/benchmarks/ (tracked: commit it to update the report's numbers)
	@test -n "$$(ls data/derived/benchmarks/*.json 2>/dev/null)" || { echo "halfcar: run make bench first" >&2; exit 1; }
	mkdir -p report/benchmarks && cp data/derived/benchmarks/*.json report/benchmarks/

study: $(STAMP) ## the 1,000-car robustness study (about four minutes on 2 cores), snapshot into report/snapshots/ (tracked; refuses a dirty tree)
	@$(BIN)/python -m halfcar.glue.snapshots table1_pm10 $(CORES)

diagnosis: $(STAMP) ## the reading search over the ambiguity register (a few minutes), snapshot into report/snapshots/ (tracked; refuses a dirty tree)
	@$(BIN)/python -m halfcar.glue.snapshots readings $(CORES)

fronts: $(STAMP) ## the weights study: trade-off fronts of every system (a few minutes on 2 cores), snapshot into report/snapshots/ (tracked; refuses a dirty tree)
	@$(BIN)/python -m halfcar.glue.snapshots fronts $(CORES)

# The SLURM path: a single-node cluster from Debian packages (needs root and apt), the
# executor plugin in its own venv (kept out of .venv: it slows every local start).
$(SLURM_VENV)/.installed: requirements.lock workflow/profiles/slurm/requirements.txt | check-python
	@test -x $(SLURM_VENV)/bin/python || $(PYTHON) -m venv $(SLURM_VENV)
	@$(SLURM_VENV)/bin/python -m pip install --quiet --disable-pip-version-check -r requirements.lock -r workflow/profiles/slurm/requirements.txt
	@$(SLURM_VENV)/bin/python -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	@touch $@

test-slurm: $(STAMP) $(SLURM_VENV)/.installed ## run the smoke study and one figure through SLURM; byte-identical to a local run
	$(BIN)/python tests/support/slurm_check.py --slurm-python $(SLURM_VENV)/bin/python

lock: check-python ## regenerate requirements.lock and workflow/envs/halfcar.yaml from pyproject.toml
	rm -rf /tmp/halfcar-lock && $(PYTHON) -m venv /tmp/halfcar-lock
	/tmp/halfcar-lock/bin/pip install --quiet -e '.[test,docs]'
	{ echo "# Exact versions of every package the build and the tests use (Python $(NEEDED_PYTHON))."; \
	  echo "# Regenerate with: make lock"; echo "setuptools==80.9.0"; echo "wheel==0.45.1"; \
	  /tmp/halfcar-lock/bin/pip freeze --exclude-editable | grep -v '^-e'; } > requirements.lock
	$(PYTHON) -m halfcar.glue.condaenv requirements.lock > workflow/envs/halfcar.yaml

clean: ## remove the paper run's generated outputs (keeps .venv, your named runs and studies, and the tracked snapshots)
	rm -rf $(filter-out data/derived/runs data/derived/studies,$(wildcard data/derived/*)) .snakemake figures/*.png figures/*.pdf report/tables \
	  report/report.* report/provenance.json report/snakemake-report.html report/build docs/_build

clean-runs: ## remove the named runs and the studies (report/runs/, report/studies/ and their intermediates)
	@echo "halfcar: removing every named run and study: report/runs/, report/studies/, data/derived/runs/, data/derived/studies/" >&2
	rm -rf report/runs report/studies data/derived/runs data/derived/studies

distclean: clean clean-runs ## also remove the named runs, the studies and the environments
	rm -rf $(VENV) $(SLURM_VENV)
