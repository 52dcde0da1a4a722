# Two commands: `make demo` and `make test`. Each sets up .venv when missing, from the
# lock file: exactly the versions (and hashes) in requirements.lock, nothing resolved.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
LOCK := requirements.lock
# The tool that re-resolves the lock (make lock), in its own environment.
PIP_TOOLS := pip-tools==7.7.0
LOCKENV := .venv-lock

.PHONY: demo test bench install-check lint typecheck pytest sysdeps venv lock clean

# A changed lock rebuilds the environment from nothing, so nothing unlocked lingers.
$(STAMP): $(LOCK) pyproject.toml
	rm -rf $(VENV)
	$(PY) -m venv $(VENV)
	$(BIN)/python -m pip install -q --require-hashes --no-deps -r $(LOCK)
	$(BIN)/python -m pip install -q --no-deps --no-build-isolation -e .
	$(BIN)/python -m pip check
	@touch $(STAMP)

venv: $(STAMP)

# Re-resolve requirements.lock from pyproject.toml's ranges (docs/upgrading.md).
lock:
	@test -x $(LOCKENV)/bin/pip-compile || { $(PY) -m venv $(LOCKENV) && \
		$(LOCKENV)/bin/python -m pip install -q '$(PIP_TOOLS)'; }
	$(LOCKENV)/bin/python scripts/lock.py --pip-compile $(LOCKENV)/bin/pip-compile

# Mesa EGL/OSMesa for MuJoCo's headless renderer (used by the simulator).
sysdeps:
	@bash scripts/sysdeps.sh

test: $(STAMP) sysdeps
	$(BIN)/ruff check avlogs tests benchmarks scripts
	$(BIN)/mypy avlogs
	$(BIN)/python -m pytest

demo: $(STAMP) sysdeps
	$(BIN)/avlogs pipeline --preset demo --out runs/demo --workers 2

bench: $(STAMP) sysdeps
	$(BIN)/python benchmarks/run_all.py

# The locked packages, then `pip install --no-deps .` (not editable) into a fresh venv,
# then the tiny pipeline from elsewhere.
install-check: sysdeps
	$(PY) scripts/install_check.py --lock $(LOCK)

clean:
	rm -rf $(VENV) $(LOCKENV) .pytest_cache .mypy_cache .ruff_cache
