# tethered-sim: every target sets up what it needs (virtual environment, install, compile).
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
export PYTHONHASHSEED := 0

.PHONY: all venv generate build check-generated test test-fast mutation mutation-explore sim figures check-paper bench export clean

all: build

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[dev]'
	touch $(STAMP)

venv: $(STAMP)

## generate: derive with SymPy and rewrite generated/*.c (commit the result)
generate: $(STAMP)
	$(PY) -m derivation.generate

## build: compile generated/*.c into build/libtethered-<hash>.so (cached by content)
build: $(STAMP)
	$(PY) -c "import sys; from tethered_sim.native import main; sys.exit(main(sys.argv[1:]))"

## check-generated: regenerate into a temporary folder and fail on any difference
check-generated: $(STAMP)
	@tmp=$$(mktemp -d) && $(PY) -m derivation.generate $$tmp >/dev/null && \
	if diff -r -q generated $$tmp; then echo "generated/ is fresh"; rm -rf $$tmp; \
	else echo "generated/ differs from the derivation: run make generate"; rm -rf $$tmp; exit 1; fi

## test: the whole test suite (CI runs this)
test: build
	$(PY) -m pytest -q

## test-fast: skip the slow closed-loop scenarios
test-fast: build
	$(PY) -m pytest -q -m "not slow"

## mutation: apply each curated mutant (tests/mutants/mutants.toml) in a scratch copy, regenerate and
## rebuild when needed, run the suite with -x; prints the kill rate and the survivors (not part of `test`).
## MUTANTS=a,b runs only those; MUTATION_ARGS passes other options (--jobs 2, --fast, --keep, --json F).
mutation: build
	$(PY) tests/mutants/run.py $(if $(MUTANTS),--only $(MUTANTS)) $(MUTATION_ARGS)

## mutation-explore: mutmut's operator mutants of MODULE against TESTS (exploration; installs mutmut)
mutation-explore: build
	$(PY) -m pip install --quiet 'mutmut==3.10.0'
	$(PY) tests/mutants/explore.py $(MODULE) $(TESTS)

## sim: the paper's task (case a, observer feedback) into results/
sim: build
	$(VENV)/bin/tethered-sim run --out results

## figures: every case of Sec. V, the Fig. 3 figures and report.md / report.json into figures/
figures: build
	$(VENV)/bin/tethered-sim cases --out figures

## check-paper: the same into paper/, failing when one of the paper's claims does not hold
check-paper: build
	$(VENV)/bin/tethered-sim cases --out paper --check

## bench: performance figures (printed and written to bench.json)
bench: build
	$(PY) bench/bench.py

## export: the controller as a self-contained C99 library in export/ (then: make -C export test)
export: build
	$(VENV)/bin/tethered-sim export --out export

clean:
	rm -rf build results figures paper .pytest_cache
