# coopdyn: `make run` and `make test` set up everything they need in .venv on first use.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
export PYTHONHASHSEED := 0

.PHONY: setup generate check-generated run test test-fast docs bench reproduce clean

setup: $(STAMP)

# PYTHONWARNINGS: setuptools' note on every editable install ("Editable installation. Please be
# careful with folders ...") says nothing about this project; only that message is silenced.
$(STAMP): pyproject.toml
	$(PY) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	PYTHONWARNINGS="ignore:Editable installation" $(BIN)/pip install --quiet -e ".[dev]"
	touch $(STAMP)

generate: $(STAMP)
	$(BIN)/python -m coopdyn_derive

check-generated: $(STAMP)
	$(BIN)/python -m coopdyn_derive --check

run: $(STAMP)
	$(BIN)/coopdyn simulate mic_flexible_contact --out out/mic_flexible_contact

reproduce: $(STAMP)
	$(BIN)/python -m coopdyn.reproduce docs

# Everything, once: the suite regenerates generated/ once and diffs it against the committed copy
# (tests/test_codegen.py), builds the docs and executes the notebooks (tests/test_docs.py).
test: $(STAMP)
	$(BIN)/python -m pytest -q

# The edit loop (under a minute): everything but the tests marked slow.
test-fast: $(STAMP)
	$(BIN)/python -m pytest -q -m "not slow"

# The documentation site into docs/_build/html, warnings as errors (notebooks executed).
docs: $(STAMP)
	$(BIN)/python -m sphinx -W --keep-going -q -b html docs docs/_build/html

bench: $(STAMP)
	$(BIN)/python -m pytest -q tests/bench --benchmark-enable --benchmark-only --benchmark-columns=min,median,mean,stddev,rounds

clean:
	rm -rf out .pytest_cache .benchmarks docs/_build docs/jupyter_execute
