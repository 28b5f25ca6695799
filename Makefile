# Every target creates or refreshes .venv by itself, so a fresh clone needs nothing done first.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: venv demo test fuzz bench docs clean chromium

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q -e ".[test]"
	touch $(STAMP)

venv: $(STAMP)

demo: $(STAMP)
	$(BIN)/grouser demo

# The console's browser tests (tests/console) drive Debian's chromium through Playwright: install it
# when it is missing and we may (root, as CI runs); elsewhere those tests skip and say why.
chromium:
	@if [ ! -x /usr/bin/chromium ] && [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
		apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q chromium; fi

# The kernels compile into the cache first, two at a time: the test workers and the processes
# they start then load them, rather than each compiling every kernel at once.
test: $(STAMP) chromium
	$(BIN)/python -m grouser.warmup --jobs 2
	$(BIN)/python -m pytest -q -n 2 tests

# The property-based hostile-input suite at length (tests/fuzz; make test runs its short profile).
fuzz: $(STAMP)
	HYPOTHESIS_PROFILE=long $(BIN)/python -m pytest -q -n 2 tests/fuzz

bench: $(STAMP)
	$(BIN)/grouser bench

# The documentation site on http://127.0.0.1:8000, rebuilt as the pages change (make test builds it
# with --strict in tests/docs/test_site.py).
docs: $(STAMP)
	$(BIN)/mkdocs serve

clean:
	rm -rf $(VENV) out .pytest_cache site
