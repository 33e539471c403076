# Two entry points (see README): `make run` and `make test` (ruff, snakefmt, lint, pytest).
# Both create .venv on first use and install pamflow with its pinned dependencies.
VENV   ?= .venv
PY     := $(VENV)/bin/python
SMK    := $(VENV)/bin/snakemake
CORES  ?= 2
CONFIG ?= config/config.yaml
# pytest-xdist workers of `make test`: the suite's LAMMPS runs are mostly one core each
TEST_WORKERS ?= $(CORES)

.PHONY: run test study lint install clean-results regression-reference

run: install
	$(SMK) --cores $(CORES) --configfile $(CONFIG)

# The accuracy-cost study of the config's `study` section (README, "Accuracy and cost").
study: install
	$(SMK) accuracy_cost --cores $(CORES) --configfile $(CONFIG)

test: install
	$(VENV)/bin/ruff check pamflow scripts tests
	$(VENV)/bin/snakefmt --check workflow
	$(SMK) --lint
	$(PY) -m pytest -q -n $(TEST_WORKERS) --dist loadgroup

lint: install
	$(VENV)/bin/ruff check pamflow scripts tests
	$(VENV)/bin/snakefmt --check workflow
	$(SMK) --lint --configfile $(CONFIG)

install: $(VENV)/.installed

$(VENV)/.installed: pyproject.toml
	test -x $(PY) || python3 -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[test]'
	touch $@

clean-results:
	rm -rf results logs

# Regenerate the CI regression reference on purpose (after a deliberate physics change).
regression-reference: install
	$(PY) -m pamflow.regression --write tests/regression/reference_moduli.csv
