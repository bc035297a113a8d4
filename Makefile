# Two entry points (see README): `make book` builds the book, `make test` runs the tests.
# Each creates the virtual environment and installs what it needs on first use.

PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
JUPYTER_BOOK_FLAGS ?= -W --keep-going

.PHONY: book test browser-test benchmark clean clean-cache dot chromium data

$(STAMP): requirements.txt pyproject.toml
	@$(PYTHON) -c 'import sys; sys.exit(0 if sys.version_info >= (3, 11) else "error: Python 3.11 or newer is needed (found " + sys.version.split()[0] + "); set PYTHON=python3.11")'
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r requirements.txt
	$(BIN)/python -m pip install --quiet --no-deps --no-build-isolation -e .
	touch $(STAMP)

# Graphviz's `dot` renders the book's diagrams.
dot:
	@command -v dot >/dev/null 2>&1 || { \
	  if [ "$$(id -u)" = 0 ]; then apt-get update -qq && apt-get install -y -qq graphviz; \
	  elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then sudo apt-get update -qq && sudo apt-get install -y -qq graphviz; \
	  else echo "error: Graphviz's dot program is missing: install it (sudo apt-get install graphviz) and run make again" >&2; exit 1; fi; }

# Debian's chromium, for the browser tests (Playwright drives it; no browser download).
chromium:
	@test -x "$${CHROMIUM:-/usr/bin/chromium}" || { \
	  if [ "$$(id -u)" = 0 ]; then apt-get update -qq && apt-get install -y -qq chromium; \
	  elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then sudo apt-get update -qq && sudo apt-get install -y -qq chromium; \
	  else echo "error: chromium is missing: install it (sudo apt-get install chromium) and run make again" >&2; exit 1; fi; }

# Download (or read from $$WALLFOLLOW_DATA) and verify the three data files.
data: $(STAMP)
	$(BIN)/python -m wallfollow fetch

_static/plotly.min.js: $(STAMP)
	mkdir -p _static
	cp "$$($(BIN)/python -c 'import plotly, pathlib; print(pathlib.Path(plotly.__file__).parent / "package_data" / "plotly.min.js")')" $@

# jupyter-cache re-executes a notebook only when its code cells change. A chapter's outputs also
# depend on the package and the pinned libraries, so when those change every chapter is
# executed again (the evaluations still come from the package's own result cache).
PACKAGE_KEY = $(shell cat wallfollow/*.py wallfollow/paper_data/* requirements.txt | sha256sum | cut -c1-16)

book: $(STAMP) dot data _static/plotly.min.js
	@all=""; if [ "$$(cat _build/.package-key 2>/dev/null)" != "$(PACKAGE_KEY)" ] && [ -d _build/.jupyter_cache ]; then \
	  echo "the package or the pins changed since the last build: executing every chapter again"; \
	  rm -rf _build/.jupyter_cache; all="--all"; fi; \
	echo "jupyter-book build . $(JUPYTER_BOOK_FLAGS) $$all"; \
	WALLFOLLOW_BOOK_BUILD=1 WALLFOLLOW_NO_PROGRESS=1 $(BIN)/jupyter-book build . $(JUPYTER_BOOK_FLAGS) $$all
	@echo $(PACKAGE_KEY) > _build/.package-key
	@echo "The book is in _build/html/index.html"

test: $(STAMP) dot
	$(BIN)/python -m pytest

# The built book in a real browser (run after `make book`).
browser-test: $(STAMP) chromium
	$(BIN)/python -m pytest -m browser tests/test_browser.py

benchmark: $(STAMP)
	$(BIN)/python benchmarks/classical.py
	$(BIN)/python benchmarks/deep.py --skip-total
	$(BIN)/python benchmarks/simulation.py
	$(BIN)/python benchmarks/build.py

clean:
	rm -rf _build _static/plotly.min.js

clean-cache:
	rm -rf .cache
