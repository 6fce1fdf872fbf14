# gbcore and its book.  `make book` and `make test` do all the set-up on a fresh machine.
SHELL := /bin/bash
PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed-stamp
VENDOR := _vendor/.stamp
NBVAL  := --nbval --nbval-sanitize-with notebooks/nbval-sanitize.cfg --nbval-current-env -n 2 --dist loadfile \
          -p tests.nbval_order --no-loadscope-reorder
export PYDEVD_DISABLE_FILE_VALIDATION := 1
# The environment is installed with its byte-code (uv's --compile-bytecode, below), so that a process starts as
# fast whether or not the shell sets PYTHONDONTWRITEBYTECODE (without it every process would compile scipy, numba,
# matplotlib, ... from source again: a CLI map 3.4 s instead of 1.5 s).  gbcore's own modules (installed
# editable) are byte-compiled on first import, so the variable is unset for what make runs.
unexport PYTHONDONTWRITEBYTECODE
# nbval compares every number a notebook prints with the one stored from the run that executed it (to nine decimals),
# and a few of those numbers hold fewer digits than that on another CPU: a gap of a few 1e-12 between two solvers is
# round-off, and a growth rate integrated in time holds the digits of its integrator's tolerance.  Their last digits
# depend on which SIMD kernels numpy and OpenBLAS choose for the CPU they run on (numpy's AVX-512 exp, sin, ... differ
# from its AVX2 ones in the last bit, and the difference grows through an adaptive time step).  On x86_64 every
# command here computes with the AVX2 kernels of both, on every CPU, so that outputs stored on one machine are
# reproduced on another (a variable already set in the environment is left as it is).
ifeq ($(shell uname -m),x86_64)
export NPY_DISABLE_CPU_FEATURES ?= X86_V4 AVX512_ICL AVX512_SPR
export OPENBLAS_CORETYPE ?= Haswell
endif

.PHONY: book book-stored test pytest nbval notebooks live clean env vendor bench browser-test browser-tests-only browser-deps \
        screenshots

env: $(STAMP)
vendor: $(VENDOR)

# The virtual environment: created if missing, reinstalled when the pins or the package change.  The pins are
# installed by uv (pinned in environment.txt itself), which downloads and unpacks in parallel: ~6 s on a fresh
# machine against ~80 s for pip.  Every installed module is byte-compiled at installation (see above): uv compiles
# the whole site-packages when it installs into it, and compileall then compiles what an environment made before
# this rule holds without byte-code (~5 s when there is nothing left to compile).
$(STAMP): environment.txt pyproject.toml Makefile
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet "$$(grep '^uv==' environment.txt)"
	$(BIN)/uv pip install --quiet --compile-bytecode --python $(BIN)/python -r environment.txt
	$(BIN)/python -m compileall -q -j 0 "$$($(BIN)/python -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')" > /dev/null
	$(BIN)/uv pip install --quiet --python $(BIN)/python --no-deps -e .
	$(BIN)/python -m ipykernel install --sys-prefix --name python3 >/dev/null
	@touch $@

# JavaScript for the static pages, from the npm registry (exact pins in js/package-lock.json),
# copied into _vendor/ so that the HTML needs no CDN.
$(VENDOR): js/package.json js/package-lock.json js/widgets-compat.js
	cd js && npm ci --no-audit --no-fund --silent
	rm -rf _vendor && mkdir -p _vendor/widgets _vendor/mathjax
	cp js/widgets-compat.js _vendor/widgets/compat.js
	cp -r js/node_modules/@jupyter-widgets/html-manager/dist/. _vendor/widgets/
	cp -r js/node_modules/mathjax/es5/. _vendor/mathjax/
	@touch $@

# Execute every notebook (as many at a time as there are cores) and build the HTML into _build/html; -W turns a
# warning or a notebook error into a failed build (book/build.py says how).  The set-up's two parts, the Python
# environment and the page JavaScript, are made at the same time (both mostly wait on downloads and the disk).
book:
	@$(MAKE) --no-print-directory -j2 env vendor
	$(BIN)/python book/build.py

# The book from the notebooks' stored outputs, executing nothing: what `make test` hands the browser tests,
# after nbval has re-executed every notebook and found its outputs unchanged (executing them a second time
# would show the same pages).
book-stored:
	@$(MAKE) --no-print-directory -j2 env vendor
	$(BIN)/python book/build.py --stored

# The whole suite: pytest, then nbval, then the browser tests.  What does not need the cores runs beside them:
# the JavaScript (npm) and chromium's installation (if missing) while numba compiles gbcore's kernels in one
# process (once per machine, cached on disk; otherwise every test process that starts before the cache is
# written compiles them again, ~7 s each) and pytest runs; the book from the stored outputs (one core, ~30 s)
# while nbval runs (which reads the same notebooks and writes none).  Their logs go to _build/ and are printed
# if they fail; the browser tests start only when all of it has passed.
test: $(STAMP)
	@mkdir -p _build
	@$(MAKE) --no-print-directory browser-deps > _build/browser-deps.log 2>&1 & deps=$$!; \
	  $(MAKE) --no-print-directory vendor > _build/vendor.log 2>&1 & vendor=$$!; \
	  $(BIN)/python -m gbcore threshold > /dev/null || exit $$?; \
	  $(MAKE) --no-print-directory pytest || exit $$?; \
	  wait $$vendor || { cat _build/vendor.log; echo "make vendor failed"; exit 1; }; \
	  $(MAKE) --no-print-directory book-stored > _build/book-stored.log 2>&1 & book=$$!; \
	  $(MAKE) --no-print-directory nbval; status=$$?; \
	  wait $$book || { cat _build/book-stored.log; echo "make book-stored failed"; exit 1; }; \
	  wait $$deps || { cat _build/browser-deps.log; echo "make browser-deps failed"; exit 1; }; \
	  test $$status -eq 0 || exit $$status; \
	  $(MAKE) --no-print-directory browser-tests-only

# The unit tests, and the numpydoc examples of every module of gbcore and of the README (run as doctests).
DOCTESTS := gbcore README.md --doctest-glob=README.md

# (-p no:nbval: the notebook plugin's import, ~2 s in every test process, is not needed here.)
pytest: $(STAMP)
	$(BIN)/python -m pytest -q -p no:nbval -n 2 --dist loadfile --ignore=tests/browser --mpl --doctest-modules tests $(DOCTESTS)

nbval: $(STAMP)
	$(BIN)/python -m pytest -q -p no:cacheprovider $(NBVAL) notebooks

# Tests in a real browser (tests/browser): the built book offline, and the explorers live under Voila.
browser-test: $(STAMP) browser-deps book-stored browser-tests-only

# (the same, on a book already built and a chromium already installed)
browser-tests-only: $(STAMP)
	GBCORE_BROWSER_TESTS=1 $(BIN)/python -m pytest -q -p no:cacheprovider -p no:nbval -n 2 tests/browser

# A full-page screenshot of every page of the book (from its stored outputs) under _build/screenshots/, taken by
# the page checks of the browser tests: what a person looks at; `make test` checks the same pages without them.
screenshots: $(STAMP) browser-deps book-stored
	GBCORE_BROWSER_TESTS=1 GBCORE_SCREENSHOTS=1 $(BIN)/python -m pytest -q -p no:cacheprovider -p no:nbval -n 2 \
	  tests/browser/test_static_book.py

# Debian's chromium, driven by playwright (never `playwright install`): installed only when missing.
browser-deps:
	@test -x /usr/bin/chromium || { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium; }

# Re-execute the notebooks in place (as many at a time as there are cores), storing outputs, widget state and
# each cell's execution time (what nbval and the book read).
notebooks: $(STAMP)
	$(BIN)/python book/build.py --in-place

# Live widgets: Voila on the loopback interface only.
live: $(STAMP)
	$(BIN)/voila notebooks --no-browser --Voila.ip=127.0.0.1 --port=8866

bench: $(STAMP)
	for b in benchmarks/*.py; do $(BIN)/python "$$b" || exit 1; done

clean:
	rm -rf _build _vendor js/node_modules .pytest_cache
	find . -name __pycache__ -prune -exec rm -rf {} +
