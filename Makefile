# Two commands: `make demo` and `make test`. Each sets up .venv when missing.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: demo test bench install-check lint typecheck pytest sysdeps venv clean

$(STAMP): pyproject.toml
	@test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	# torch first, pinned: this exact spec takes the CPU build that lies on disk here.
	$(BIN)/python -m pip install -q torch==2.13.0
	$(BIN)/python -m pip install -q -e '.[dev]'
	@touch $(STAMP)

venv: $(STAMP)

# Mesa EGL/OSMesa for MuJoCo's headless renderer (used by the simulator).
sysdeps:
	@bash scripts/sysdeps.sh

test: $(STAMP) sysdeps
	$(BIN)/ruff check avlogs tests benchmarks
	$(BIN)/mypy avlogs
	$(BIN)/python -m pytest

demo: $(STAMP) sysdeps
	$(BIN)/avlogs pipeline --preset demo --out runs/demo --workers 2

bench: $(STAMP) sysdeps
	$(BIN)/python benchmarks/run_all.py

# `pip install .` (not editable) into a fresh venv, then the tiny pipeline from elsewhere.
install-check: sysdeps
	$(PY) scripts/install_check.py

clean:
	rm -rf $(VENV) .pytest_cache .mypy_cache .ruff_cache
