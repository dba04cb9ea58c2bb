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
NB_TIMEOUT := 600
# Fixed dates in PDFs and no per-run metadata: rebuilds are byte-identical.
export SOURCE_DATE_EPOCH := 0
export PYTHONHASHSEED := 0
export PYDEVD_DISABLE_FILE_VALIDATION := 1

.DEFAULT_GOAL := help
.PHONY: help venv all notebooks test unit nbval sync lint format lab run report bench lock clean simulate

help: ## list every target
	@grep -hE '^[a-zA-Z_-]+:.*## ' $(MAKEFILE_LIST) | awk 'BEGIN {FS = ":.*## "}; {printf "  make %-10s %s\n", $$1, $$2}'
	@echo "  variables: NB=01 PARAMS='-p speed_kmh 30' for 'make run'"

$(STAMP): requirements.lock pyproject.toml
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --disable-pip-version-check --quiet -r requirements.lock
	$(BIN)/python -m pip install --disable-pip-version-check --quiet --no-deps --no-build-isolation -e .
	$(BIN)/python -m ipykernel install --sys-prefix --name $(KERNEL) --display-name "pedthrow (Python 3.11)" >/dev/null
	@touch $@

venv: $(STAMP) ## create .venv from the pinned lock (done automatically by the other targets)

all: $(STAMP) ## rebuild every notebook (executed by papermill, outputs written back) and every figure
	@for nb in $(NOTEBOOKS); do \
	  $(BIN)/python -m pedthrow.build execute notebooks/$$nb --kernel $(KERNEL) --timeout $(NB_TIMEOUT); \
	done
	$(BIN)/python -m pedthrow.build status

test: lint unit sync nbval ## lint, unit tests, notebook pairing check and nbval over every notebook

unit: $(STAMP) ## unit tests only (pytest tests/)
	$(BIN)/python -m pytest tests -q

sync: $(STAMP) ## check that each notebooks/*.py and its .ipynb hold the same cells
	$(BIN)/python -m pedthrow.build check-sync $(addprefix notebooks/,$(NOTEBOOKS))

nbval: $(STAMP) ## rerun every notebook and compare with its stored outputs (nbval)
	@if [ -n "$(NOTEBOOKS)" ]; then \
	  $(BIN)/python -m pytest -q -p no:cacheprovider --nbval --nbval-current-env \
	    --nbval-sanitize-with notebooks/nbval_sanitize.cfg --nbval-cell-timeout $(NB_TIMEOUT) \
	    $(addprefix notebooks/,$(addsuffix .ipynb,$(NOTEBOOKS))); \
	else echo "no notebooks yet"; fi

lint: $(STAMP) ## ruff lint and format check
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

format: $(STAMP) ## apply ruff's fixes and formatting
	$(BIN)/ruff check --fix .
	$(BIN)/ruff format .

lab: $(STAMP) ## open JupyterLab on the notebooks
	$(BIN)/jupyter lab notebooks

run: $(STAMP) ## run one notebook with other parameters into build/: make run NB=01 PARAMS='-p speed_kmh 30'
	@test -n "$(NB)" || { echo "give NB=01 (a notebook number)"; exit 2; }
	$(BIN)/python -m pedthrow.build run --kernel $(KERNEL) --timeout $(NB_TIMEOUT) $(NB) -- $(PARAMS)

report: $(STAMP) ## static HTML report of every executed notebook, with an index, in build/report/
	$(BIN)/python -m pedthrow.build report --out build/report

bench: $(STAMP) ## benchmarks: 10^6-sample reconstruction, forward model vs a Python loop, make all vs its floor
	$(BIN)/python benchmarks/bench.py

simulate: $(STAMP) ## re-run the open multibody grid (MuJoCo; a few minutes on 2 cores) into data/generated/open_multibody*.csv
	$(BIN)/pedthrow simulate --grid data/generated/open_multibody.csv \
	  --details data/generated/open_multibody_details.csv \
	  --sensitivity data/generated/open_multibody_sensitivity.csv
	$(BIN)/pedthrow simulate --vehicle SUV --pedestrian male50 --speed-kmh 40 \
	  --frames data/generated/open_frames_SUV_male50_40.csv > /dev/null

.PHONY: mutate
mutate: $(STAMP) ## mutation testing (mutmut; config in pyproject): impact, throw, fit, reconstruct, formulas; MUTANTS='src.pedthrow.formulas*' for a subset; long, not in make test
	rm -rf mutants
	$(BIN)/mutmut run --max-children 2 $(MUTANTS)
	$(BIN)/mutmut results --all true

lock: ## regenerate requirements.lock from a fresh venv of pyproject.toml's pins (then update environment.yml)
	rm -rf build/lockenv && $(PYTHON) -m venv build/lockenv
	build/lockenv/bin/pip install --quiet --upgrade setuptools wheel -e '.[notebooks,multibody,dev]'
	{ sed -n '1,3p' requirements.lock; build/lockenv/bin/pip freeze --all --exclude-editable | grep -v -e '^pedthrow' -e '^pip=='; } > requirements.lock.new
	mv requirements.lock.new requirements.lock

clean: ## remove build/ and .venv
	rm -rf build $(VENV)
