# coopdyn: `make run` and `make test` set up everything they need in .venv on first use.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
export PYTHONHASHSEED := 0

.PHONY: setup generate check-generated run test bench reproduce clean

setup: $(STAMP)

$(STAMP): pyproject.toml
	$(PY) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e ".[dev]"
	touch $(STAMP)

generate: $(STAMP)
	$(BIN)/python -m coopdyn_derive

check-generated: $(STAMP)
	$(BIN)/python -m coopdyn_derive --check

run: $(STAMP)
	$(BIN)/coopdyn simulate mic_flexible_contact --out out/mic_flexible_contact

reproduce: $(STAMP)
	$(BIN)/python -m coopdyn.reproduce docs

test: $(STAMP) check-generated
	$(BIN)/python -m pytest -q

bench: $(STAMP)
	$(BIN)/python -m pytest -q tests/bench --benchmark-enable --benchmark-only --benchmark-columns=min,median,mean,stddev,rounds

clean:
	rm -rf out .pytest_cache .benchmarks
