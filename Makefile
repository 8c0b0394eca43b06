# One command does everything: each target builds the virtual environment first.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: venv test demo bench wheel-check clean

venv: $(STAMP)

# Reinstall whenever pyproject.toml changes, so a fresh clone and an old checkout agree.
$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test,plot]'
	touch $(STAMP)

# on every core (pytest-xdist; a file's tests on one worker, in order: some check what the file's
# earlier tests saw); `make test PYTEST_ARGS=` runs in one process
PYTEST_ARGS ?= -n auto --dist loadfile
test: $(STAMP)
	$(BIN)/python -m pytest $(PYTEST_ARGS)

demo: $(STAMP)
	bash scripts/demo.sh

bench: $(STAMP)
	$(BIN)/python bench/run.py

# the wheel alone, installed outside the checkout, lists the bank and grades a sample (CI runs it)
wheel-check: $(STAMP)
	bash scripts/wheel_check.sh

clean:
	rm -rf $(VENV) build *.egg-info
