# machdyn — the two commands a new user needs: `make reproduce` and `make test`.
# Both create .venv from environment.txt when it is missing (Python 3.11, no virtualenv needed).
PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
JOBS   ?= 2

.PHONY: reproduce test validate bench venv freeze clean help snapshot

help:
	@echo "make reproduce   regenerate every figure and figures/report.json + REPORT.md"
	@echo "make test        full test suite, including nbval over every notebook"
	@echo "make validate    slow validations (tests marked slow)"
	@echo "make bench       benchmarks/ (compiled kernel vs references, ratios)"
	@echo "make snapshot    rewrite tests/snapshots/fast_rows.json from the last make test"

venv: $(STAMP)

$(STAMP): environment.txt pyproject.toml
	@test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet -r environment.txt
	$(PY) -m ipykernel install --sys-prefix --name python3 --display-name "Python 3 (machdyn)" >/dev/null
	@# the kernel runs on this machine only (loopback); its "TCP without encryption" start-up
	@# warning would otherwise open every notebook run's output: keep the kernel app's log to errors
	$(PY) -c "import json, sys, pathlib; p = pathlib.Path(sys.prefix, 'share/jupyter/kernels/python3/kernel.json'); k = json.loads(p.read_text()); a = '--IPKernelApp.log_level=ERROR'; k['argv'] += [] if a in k['argv'] else [a]; p.write_text(json.dumps(k, indent=1))"
	@touch $(STAMP)

reproduce: $(STAMP)
	$(PY) -m machdyn reproduce --jobs $(JOBS)

# Two workers (CI has 2 cores); --dist loadfile keeps each notebook in one kernel.
# 1. tests  2. every notebook in fast mode under nbval (rows to build/nbval/)  3. those rows
# against the committed snapshot (tests/snapshots/; change it only with `make snapshot`).
test: $(STAMP)
	rm -rf build/nbval
	MPLBACKEND=Agg $(PY) -m pytest -q -n $(JOBS) --dist loadfile --durations=25 -m "not slow and not snapshot" tests
	MPLBACKEND=Agg $(PY) -m pytest -q -n $(JOBS) --dist loadfile --nbval-lax -p no:cacheprovider notebooks
	MPLBACKEND=Agg $(PY) -m pytest -q -p no:cacheprovider -m snapshot tests/test_fast_snapshot.py

# Rewrite the fast-row snapshot from the last `make test` (prints the diff it writes).
snapshot: $(STAMP)
	$(PY) -m machdyn snapshot --update

# Slow validations (tests marked slow); exit code 5 (none selected) is not a failure.
validate: $(STAMP)
	MPLBACKEND=Agg $(PY) -m pytest -q -n $(JOBS) -m slow tests || test $$? -eq 5

bench: $(STAMP)
	$(PY) benchmarks/run_all.py

freeze: $(STAMP)
	$(PY) -m pip freeze --exclude-editable | grep -vi '^machdyn' > /tmp/machdyn-freeze.txt
	{ head -2 environment.txt; cat /tmp/machdyn-freeze.txt; echo "-e ."; } > environment.txt

clean:
	rm -rf build .pytest_cache
