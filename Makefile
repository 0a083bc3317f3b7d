# Every target builds .venv from the pinned requirements first; nothing is installed by hand.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
export MUJOCO_GL ?= egl

.PHONY: venv test lint kick bench eval models clean

venv: $(STAMP)

$(STAMP): requirements.txt setup.py setup.cfg
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -r requirements.txt
	$(PY) -m pip install -q --no-deps --no-build-isolation -e .
	touch $(STAMP)

# pytest exits 5 when it collected nothing; that is a failure here, never a pass.
test: $(STAMP)
	$(PY) -m pytest -q; rc=$$?; \
	if [ $$rc -eq 5 ]; then echo "make test: pytest collected no tests" >&2; exit 1; fi; exit $$rc

lint: $(STAMP)
	$(VENV)/bin/ruff check dmp_kick test setup.py
	$(VENV)/bin/ruff format --check dmp_kick test setup.py

kick: $(STAMP)
	$(VENV)/bin/dmp-kick kick

bench: $(STAMP)
	$(VENV)/bin/dmp-kick bench

eval: $(STAMP)
	$(VENV)/bin/dmp-kick eval

# Regenerate the committed model files from the parameter table.
models: $(STAMP)
	$(VENV)/bin/dmp-kick export-model models

clean:
	rm -rf $(VENV) build install log *.egg-info
