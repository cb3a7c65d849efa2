# rocketbook — every target works without an activated virtualenv.
# .venv is bootstrapped from environment.txt on first use and rebuilt only when it is
# missing or environment.txt is newer than its stamp; the package (pyproject.toml, editable)
# and the chapters' kernel (tools/kernel.py) are reinstalled when they change.

SHELL   := /bin/bash
PYTHON3 ?= python3
VENV    := .venv
PY      := $(VENV)/bin/python
STAMP   := $(VENV)/.rocketbook-stamp
READY   := $(VENV)/.rocketbook-ready
# The English HTML and single-page builds read the same sources with the same settings: they
# share Sphinx's parsed pages (the second build reads none again; its output is the same as
# on its own).  The Japanese edition (another language) and gettext keep their own.
DOCTREES := book/_build/doctrees

# Deterministic SymPy output (set iteration order) for every target.
export PYTHONHASHSEED := 0
# Jupyter: look in the venv before per-user dirs, so no stray user kernelspec named
# `rocketbook` (or `python3`) can shadow the venv's own; use the new platformdirs paths.
export JUPYTER_PREFER_ENV_PATH := 1
export JUPYTER_PLATFORM_DIRS := 1
# Python writes its bytecode caches, whatever the caller's shell says: uv installs no .pyc
# (tools/bootstrap.py), and every pytest worker and Sphinx build would otherwise compile the
# same modules again, and pytest rewrite hypothesis' 76 modules in each worker.
unexport PYTHONDONTWRITEBYTECODE
# What the chapters' kernel sees is decided by tools/kernel.py, not by the caller's shell.

.PHONY: all venv book book-ja pdf test test-fast fuzz lab codegen bench clean help

all: book

help:
	@echo "make book     build the HTML book (book/_build/html/index.html)"
	@echo "make book-ja  the Japanese edition (book/_build/html-ja/index.html)"
	@echo "make pdf      the whole book as one PDF (book/_build/rocketbook.pdf)"
	@echo "make test     run tests/ and every book/*.ipynb under nbval"
	@echo "make test-fast  the unit and derivation tests only (no chapter, build or browser)"
	@echo "make lab      JupyterLab on book/ (edit a chapter's parameters cell, rerun)"
	@echo "make codegen  re-execute deriving chapters, writing rocketbook/generated/"
	@echo "make fuzz     long property-based run of the accuracy contract (hypothesis)"
	@echo "make bench    performance benchmark (python -m rocketbook.bench, the live designer)"
	@echo "make clean    remove .venv, the build and caches"

venv: $(READY)

# The pinned packages (setuptools, the build backend, among them), installed by uv with
# pip's own configuration, or by pip if uv cannot (tools/bootstrap.py).
$(STAMP): environment.txt tools/bootstrap.py
	rm -rf $(VENV)
	$(PYTHON3) -m venv $(VENV)
	$(PYTHON3) tools/bootstrap.py $(PY) environment.txt
	touch $(STAMP)

# The package, editable, with no dependency resolved afresh; the chapters' kernel, its
# environment and Matplotlib's font cache in it (tools/kernel.py).
$(READY): $(STAMP) pyproject.toml tools/kernel.py
	$(PY) -m pip install --no-deps --no-build-isolation --quiet -e .
	$(PY) tools/kernel.py --install
	touch $(READY)

book: $(READY)
	$(PY) -m sphinx -W --keep-going -b html -d $(DOCTREES) book book/_build/html
	@echo
	@echo "The book is built. Open: $(CURDIR)/book/_build/html/index.html"

# The Japanese edition (Sphinx's i18n): extract every message of the English book, bring the
# catalogues book/locales/ja/LC_MESSAGES/*.po up to date (new messages empty, changed ones
# fuzzy: a translator's work list), then build with language=ja into its own directory.
# Untranslated or fuzzy messages fall back to English; the English build is untouched.
# (-E: the messages are read afresh every time, or a stale environment would drop
# messages from the templates and sphinx-intl would mark their translations obsolete.)
book-ja: $(READY)
	$(PY) -m sphinx -W --keep-going -E -b gettext book book/_build/gettext
	$(VENV)/bin/sphinx-intl update -p book/_build/gettext -l ja -d book/locales --line-width -1
	$(PY) -m sphinx -W --keep-going -b html -D language=ja book book/_build/html-ja
	@echo
	@echo "The Japanese edition is built. Open: $(CURDIR)/book/_build/html-ja/index.html"

# One PDF for printing: Sphinx's single-page HTML, printed by headless Chromium (Debian's
# /usr/bin/chromium, as the browser tests use); math typeset by the build's own MathJax.
pdf: $(READY)
	$(PY) -m sphinx -W --keep-going -b singlehtml -d $(DOCTREES) book book/_build/singlehtml
	$(PY) tools/print_pdf.py book/_build/singlehtml book/_build/rocketbook.pdf
	@echo "The PDF is built: $(CURDIR)/book/_build/rocketbook.pdf"

test: $(READY)
	$(PY) -m pytest -n 2 --dist loadfile

# The unit and derivation tests only (no chapter, no build, no browser): under a minute.
test-fast: $(READY)
	$(PY) -m pytest -n 2 --dist loadfile -m "not slow and not build and not browser" tests

# The property tests of the accuracy contract, many random examples instead of the fixed set
# `make test` runs; hypothesis keeps what it finds in .hypothesis/ and replays it next time.
fuzz: $(READY)
	HYPOTHESIS_PROFILE=fuzz $(PY) -m pytest -n 2 tests/test_properties.py

lab: $(READY)
	$(VENV)/bin/jupyter lab --notebook-dir=book $(if $(filter 0,$(shell id -u)),--allow-root)

codegen: $(READY)
	ROCKETBOOK_CODEGEN=write $(PY) tools/execute_notebooks.py --contains 'codegen.module(' book

bench: $(READY)
	$(PY) -m rocketbook.bench
	$(PY) tools/bench_live.py

clean:
	rm -rf $(VENV) book/_build book/jupyter_execute jupyter_execute .jupyter_cache book/.jupyter_cache .pytest_cache .hypothesis build *.egg-info
	find . -path ./.git -prune -o \( -name __pycache__ -o -name .ipynb_checkpoints \) -type d -prune -exec rm -rf {} +
