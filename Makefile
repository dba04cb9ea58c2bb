# pedthrow: make help lists every target.
# The first target that needs it creates .venv from requirements.lock (python3 >= 3.11 and pip only; no conda).

SHELL := /bin/bash
.SHELLFLAGS := -eu -o pipefail -c
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
KERNEL := pedthrow
# Every notebook, in reading order; each is notebooks/NAME.py (jupytext percent) paired with NAME.ipynb.
NOTEBOOKS := $(sort $(basename $(notdir $(wildcard notebooks/[0-9][0-9]_*.py))))
# make all and make test start the longest notebooks first (about 15, 8 and 7 s on 2 cores), so
# that the short ones fill the other slot instead of the long one starting last.
NB_LONGEST := 07_open_multibody 00_impact_mechanics 08_real_world
NB_ORDER := $(foreach n,$(NB_LONGEST),$(filter $(n),$(NOTEBOOKS))) $(filter-out $(NB_LONGEST),$(NOTEBOOKS))
NB_TIMEOUT := 600
# Notebooks executed at once by `make all`.
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
# pytest-xdist for the unit tests: JOBS + 1 processes (many tests wait on a kernel, a browser or a
# subprocess, and one more worker than cores keeps the cores busy meanwhile: on 2 cores, 2 workers
# took 200 s alone, 3 took 165 s); each test module stays on one process (loadscope), so a module's
# shared fixtures (the notebook re-runs, the report) are built once; modules go out in collection
# order, the longest first (tests/conftest.py), not by test count.
XDIST ?= -n $(shell echo $$(( $(JOBS) + 1 ))) --dist loadscope --no-loadscope-reorder
# Extra arguments for `make lab`, e.g. LAB_ARGS='--port 8890 --no-browser'.
LAB_ARGS ?=
ROOT_FLAG := $(if $(filter 0,$(shell id -u)),--allow-root,)
# The project root is this checkout (pedthrow.paths), whichever checkout the environment's
# editable install points at.
export PEDTHROW_ROOT := $(CURDIR)
# Fixed dates in PDFs and no per-run metadata: rebuilds are byte-identical.
export SOURCE_DATE_EPOCH := 0
export PYTHONHASHSEED := 0
export PYDEVD_DISABLE_FILE_VALIDATION := 1
# Python's bytecode cache stays on for what make runs, even where the environment turns it off
# (PYTHONDONTWRITEBYTECODE=1): without it every process compiles pedthrow again, and pytest
# rewrites every test module again in each of its workers. The caches are __pycache__/
# folders beside the sources, which git ignores.
export PYTHONDONTWRITEBYTECODE :=

.DEFAULT_GOAL := help
.PHONY: help venv all notebooks test test-install unit nbval sync lint format lab run report bench bench-readme lock clean simulate

help: ## list every target
	@grep -hE '^[a-zA-Z_-]+:.*## ' $(MAKEFILE_LIST) | awk 'BEGIN {FS = ":.*## "}; {printf "  make %-10s %s\n", $$1, $$2}'
	@echo "  variables: NB=01 PARAMS='-p speed_kmh 30' (lists: PARAMS=\"-y 'speeds_kmh: [20, 40]'\") NAME=folder for 'make run';"
	@echo "             JOBS=2 for 'make all' and 'make unit' (JOBS + 1 workers); NB_OUT=DIR for 'make all' into DIR (committed files untouched);"
	@echo "             LAB_ARGS='--port 8890' for 'make lab'"

$(STAMP): requirements.lock pyproject.toml
	@echo "creating the environment .venv from requirements.lock (first run only: about 2 minutes, longer without a pip cache)"
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	@echo "[1/3] installing the $$(grep -c '==' requirements.lock) pinned packages of requirements.lock"
	@$(BIN)/python -m pip install --disable-pip-version-check --quiet -r requirements.lock
	@echo "[2/3] installing pedthrow from this checkout (editable; the command .venv/bin/pedthrow)"
	@$(BIN)/python -m pip install --disable-pip-version-check --quiet --no-deps --no-build-isolation -e .
	@echo "[3/3] registering the Jupyter kernel '$(KERNEL)'"
	@$(BIN)/python -m ipykernel install --sys-prefix --name $(KERNEL) --display-name "pedthrow (Python 3.11)" >/dev/null
	@touch $@
	@echo "done: run .venv/bin/pedthrow --help (or 'source .venv/bin/activate', then pedthrow --help)"

venv: $(STAMP) ## create .venv from the pinned lock (done automatically by the other targets)

# NB_OUT=DIR: the executed notebooks, figures and checks go to DIR (make bench times the build
# that way); the committed files and the README are not touched.
NB_OUT ?=
all: $(STAMP) ## rebuild every notebook (executed by papermill, outputs written back) and every figure
	@echo "make all: executing $(words $(NOTEBOOKS)) notebooks, $(JOBS) at a time"
	@$(if $(NB_OUT),PEDTHROW_FIGURES=$(abspath $(NB_OUT))/figures) $(BIN)/python -m pedthrow.notebook.build \
	  execute $(addprefix notebooks/,$(NB_ORDER)) --jobs $(JOBS) --kernel $(KERNEL) --timeout $(NB_TIMEOUT) \
	  $(if $(NB_OUT),--out $(abspath $(NB_OUT)))
	@$(if $(NB_OUT),echo "outputs in $(NB_OUT)",$(BIN)/python -m pedthrow.notebook.build status)

# make nb-01_single_suv_case: one notebook alone. make all executes every notebook from one
# process, JOBS at a time (python -m pedthrow.notebook.build execute --jobs: papermill is
# imported once, not once per notebook); each writes only its own .ipynb, figures and checks,
# so the output does not depend on the order.
nb-%: $(STAMP)
	@$(if $(NB_OUT),PEDTHROW_FIGURES=$(abspath $(NB_OUT))/figures) $(BIN)/python -m pedthrow.notebook.build \
	  execute notebooks/$* --kernel $(KERNEL) --timeout $(NB_TIMEOUT) $(if $(NB_OUT),--out $(abspath $(NB_OUT)))

# make test: the lint first (a second), then the unit tests (JOBS + 1 pytest-xdist workers), nbval (one
# process, one notebook's kernel at a time) and the pairing check side by side, so that the
# cores stay busy while one of them waits on a kernel or a browser.
test: lint ## lint, then unit tests, nbval over every notebook and the notebook pairing check side by side
	@$(MAKE) --no-print-directory --output-sync=target -j3 unit nbval sync

unit: $(STAMP) ## unit tests only (pytest tests/, JOBS + 1 processes; the wheel install test is make test-install)
	$(BIN)/python -m pytest tests -q -m "not install" $(XDIST)

test-install: $(STAMP) ## build the wheel, install it in a fresh venv, run pedthrow speed and report from an empty folder (about a minute)
	$(BIN)/python -m pytest tests/test_install.py -q -m install

sync: $(STAMP) ## check that each notebooks/*.py and its .ipynb hold the same cells
	$(BIN)/python -m pedthrow.notebook.build check-sync $(addprefix notebooks/,$(NOTEBOOKS))

# nbval compares text outputs; image/png outputs are skipped by nbval's default (their
# text/plain is compared), since PNG bytes are checked by make all: a shown figure is the saved
# PNG itself (tests/notebook/test_stored_outputs.py).
# The re-executed notebooks save their figures and checks into build/nbval/NAME (PEDTHROW_FIGURES,
# set for each notebook by the plugin tests/nbval_figures.py), never into the committed figures/.
NBVAL := $(BIN)/python -m pytest -q -p no:cacheprovider -p tests.nbval_figures \
  --nbval --nbval-current-env \
  --nbval-sanitize-with notebooks/nbval_sanitize.cfg --nbval-cell-timeout $(NB_TIMEOUT)

nbval: $(STAMP) ## rerun every notebook and compare with its stored outputs (nbval; one pytest process, a kernel per notebook, one at a time)
	@if [ -n "$(NOTEBOOKS)" ]; then $(NBVAL) $(addprefix notebooks/,$(addsuffix .ipynb,$(NB_ORDER))); \
	else echo "no notebooks yet"; fi

nbval-%: $(STAMP) ## one notebook: make nbval-01_single_suv_case
	@$(NBVAL) notebooks/$*.ipynb

lint: $(STAMP) ## ruff lint and format check, and the layers contract (import-linter)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	$(BIN)/lint-imports --no-cache

format: $(STAMP) ## apply ruff's fixes and formatting
	$(BIN)/ruff check --fix .
	$(BIN)/ruff format .

lab: $(STAMP) ## open JupyterLab on the notebooks (LAB_ARGS='--port 8890 --no-browser'; --allow-root added as root)
	$(BIN)/jupyter lab notebooks $(ROOT_FLAG) $(LAB_ARGS)

# NB, PARAMS and NAME reach Python through the environment, unexpanded ($(value ...)): no shell
# ever reads them, so backquotes, $(...) and ; in a value are characters, not commands.
run: export PEDTHROW_NB = $(value NB)
run: export PEDTHROW_PARAMS = $(value PARAMS)
run: export PEDTHROW_RUN_NAME = $(value NAME)
run: $(STAMP) ## run one notebook with other parameters into build/run/NAME/: make run NB=01 PARAMS='-p speed_kmh 30'
	@$(BIN)/python -m pedthrow.notebook.build run --from-env --kernel $(KERNEL) --timeout $(NB_TIMEOUT)

.PHONY: docs  # docs/ is also a folder: without this, make would find it up to date
docs: $(STAMP) ## the book: pages (docs/), executed notebooks (not re-run) and API reference, offline, in build/docs/
	$(BIN)/python docs/make_book.py --out build/docs

report: docs ## the same as make docs (the book replaces the old HTML report)

bench: $(STAMP) ## benchmarks (10^6-sample reconstruction, forward model vs a loop, make all vs its floor): prints, writes build/bench.md
	$(BIN)/python benchmarks/bench.py --out build/bench.md

bench-readme: $(STAMP) ## run the benchmarks and write their table into README.md and docs/benchmarks.md (the only target that edits them)
	$(BIN)/python benchmarks/bench.py --out build/bench.md --readme

simulate: $(STAMP) ## re-run the open multibody model (MuJoCo; 3-D grid, planar comparison grid, timestep convergence: about 10 minutes on 2 cores) into data/generated/open_multibody*.csv
	$(BIN)/pedthrow simulate --model 3d --grid data/generated/open_multibody.csv \
	  --details data/generated/open_multibody_details.csv \
	  --sensitivity data/generated/open_multibody_sensitivity.csv
	$(BIN)/pedthrow simulate --model planar --grid data/generated/open_multibody_planar.csv \
	  --details data/generated/open_multibody_planar_details.csv
	$(BIN)/pedthrow simulate --model 3d --vehicle SUV --pedestrian male50 --speed-kmh 40 \
	  --frames data/generated/open_frames_SUV_male50_40.csv > /dev/null
	$(BIN)/pedthrow simulate --model 3d --vehicle sedan --pedestrian male50 --speed-kmh 40 \
	  --convergence data/generated/open_multibody_convergence.csv
	$(BIN)/pedthrow simulate --model 3d --calibration data/generated/open_multibody_calibration.csv

.PHONY: mutate mutate-resume mutate-survivors mutate-summary mutate-sample mutate-sample-extend mutate-sample-survivors
# make mutate-sample: PER_MODULE mutants of every module, drawn with SEED (see benchmarks/mutate_sample.py).
PER_MODULE ?= 40
SEED ?= 0
MUTATE_RESULTS := build/mutate_results.txt
SAMPLE := benchmarks/mutate_sample.py
EQUIVALENT := benchmarks/results/mutation_equivalent.md
mutate: $(STAMP) ## mutation testing from scratch (mutmut; config in pyproject) of the whole package; MUTANTS='pedthrow.model.formulas.*' for a subset; many hours on 2 cores, not in make test
	rm -rf mutants
	$(BIN)/mutmut run --max-children 2 $(MUTANTS)
	@$(MAKE) --no-print-directory mutate-summary

mutate-sample: $(STAMP) ## a seeded sample of PER_MODULE (40) mutants per module of the whole package, from scratch: kill rate per module with its 95 % interval, into build/mutate_sample.md (~20 min of test statistics and clean tests, then ~6 s per mutant on 2 cores: PER_MODULE=10 about an hour)
	rm -rf mutants && mkdir -p build
	$(BIN)/python $(SAMPLE) generate > build/mutants_all.txt
	$(BIN)/python $(SAMPLE) draw --per-module $(PER_MODULE) --seed $(SEED) > build/mutate_sample.txt
	@echo "$$(wc -l < build/mutate_sample.txt) of $$(wc -l < build/mutants_all.txt) mutants drawn ($(PER_MODULE) per module, seed $(SEED)) at $$(git rev-parse --short HEAD)"
	git rev-parse HEAD > build/mutate_sample_commit.txt
	$(BIN)/mutmut run --max-children 2 $$(cat build/mutate_sample.txt)
	@$(MAKE) --no-print-directory _mutate-sample-table

mutate-sample-extend: $(STAMP) ## grow the last sample to PER_MODULE per module (same SEED; the smaller sample is part of the larger) and run only the mutants not yet decided, at the same code
	@test "$$(cat build/mutate_sample_commit.txt)" = "$$(git rev-parse HEAD)" || { echo "the last sample was drawn at another commit: make mutate-sample"; exit 2; }
	$(BIN)/python $(SAMPLE) draw --per-module $(PER_MODULE) --seed $(SEED) > build/mutate_sample.txt
	$(BIN)/mutmut results --all true > build/mutate_sample_results.txt
	$(BIN)/python $(SAMPLE) undecided build/mutate_sample.txt build/mutate_sample_results.txt > build/mutate_sample_todo.txt
	@echo "$$(wc -l < build/mutate_sample.txt) mutants in the sample ($(PER_MODULE) per module, seed $(SEED)), $$(wc -l < build/mutate_sample_todo.txt) to run"
	test ! -s build/mutate_sample_todo.txt || $(BIN)/mutmut run --max-children 2 $$(cat build/mutate_sample_todo.txt)
	@$(MAKE) --no-print-directory _mutate-sample-table

mutate-sample-survivors: $(STAMP) ## re-run the last sample's survivors against today's tests; the table shows the first run beside the final one (build/mutate_sample_final.md)
	$(BIN)/mutmut results --all true > build/mutate_sample_results.txt
	test -f build/mutate_sample_results_first.txt || cp build/mutate_sample_results.txt build/mutate_sample_results_first.txt
	$(BIN)/python $(SAMPLE) survivors build/mutate_sample.txt build/mutate_sample_results.txt > build/mutate_sample_survivors.txt
	@echo "$$(wc -l < build/mutate_sample_survivors.txt) survivors to re-run"
	test ! -s build/mutate_sample_survivors.txt || $(BIN)/mutmut run --max-children 2 $$(cat build/mutate_sample_survivors.txt)
	$(BIN)/mutmut results --all true > build/mutate_sample_results.txt
	$(BIN)/python $(SAMPLE) summary build/mutate_sample.txt build/mutate_sample_results.txt --equivalent $(EQUIVALENT) --before build/mutate_sample_results_first.txt | tee build/mutate_sample_final.md

_mutate-sample-table:
	$(BIN)/mutmut results --all true > build/mutate_sample_results.txt
	cp build/mutate_sample_results.txt build/mutate_sample_results_first.txt
	$(BIN)/python $(SAMPLE) summary build/mutate_sample.txt build/mutate_sample_results.txt | tee build/mutate_sample.md

mutate-resume: $(STAMP) ## continue an interrupted make mutate (mutants already decided are kept; changed functions are re-run)
	$(BIN)/mutmut run --max-children 2
	@$(MAKE) --no-print-directory mutate-summary

mutate-survivors: $(STAMP) ## re-run the mutants that survived or that no test reached, against today's tests and code, overlaid on the last run
	@mkdir -p build
	$(BIN)/mutmut results --all true > build/mutate_results_before.txt
	$(BIN)/mutmut run --max-children 2 $$(awk -F': ' '/: (survived|no tests)$$/ {gsub(/ /, "", $$1); print $$1}' build/mutate_results_before.txt)
	$(BIN)/mutmut results --all true > $(MUTATE_RESULTS)
	$(BIN)/python benchmarks/mutation_summary.py --functions build/mutate_results_before.txt $(MUTATE_RESULTS) | tee build/mutate.txt

mutate-summary: $(STAMP) ## kill rate of the last mutation run, per module, into build/mutate.txt
	@mkdir -p build
	$(BIN)/mutmut results --all true > $(MUTATE_RESULTS)
	$(BIN)/python benchmarks/mutation_summary.py --functions $(MUTATE_RESULTS) | tee build/mutate.txt

lock: ## regenerate requirements.lock from a fresh venv of pyproject.toml's pins (then update environment.yml)
	rm -rf build/lockenv && $(PYTHON) -m venv build/lockenv
	build/lockenv/bin/pip install --quiet --upgrade setuptools wheel -e '.[notebooks,multibody,dev,docs,report]'
	{ sed -n '1,3p' requirements.lock; build/lockenv/bin/pip freeze --all --exclude-editable | grep -v -e '^pedthrow' -e '^pip=='; } > requirements.lock.new
	mv requirements.lock.new requirements.lock

clean: ## remove build/ and .venv
	rm -rf build $(VENV)
