# Thin wrapper: `make build`, `make demo`, `make test`, `make test-view`, `make test-sanitize`,
# `make test-cluster`, `make fuzz`, `make gallery`. CMake does the real work in build/; the
# replay page's bundle (web/, `make web`) is built by esbuild from web/node_modules.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
DEMO_SCENARIO ?= scenarios/in_air_walking.yaml

SANITIZE_DIR ?= build-sanitize
PYTHON_DIR ?= build-python
PYTHON ?= /usr/bin/python3
FUZZ_DIR ?= build-fuzz
FUZZ_SECONDS ?= 600
FUZZ_INPUTS ?= scenario model urdf

BENCH_RUNS ?= 5

.PHONY: deps simbody web build demo test test-view test-python test-pip python test-sanitize test-cluster fuzz bench gallery clean

deps:
	bash scripts/install-deps.sh

# Simbody built from Debian's source with NDEBUG, static, into .deps/simbody (once; 5-8 min on 2 cores)
simbody: deps
	bash scripts/build-simbody.sh

# The replay page (hydroleg view): web/'s modules with three.js and uPlot from npm (pinned by
# web/package-lock.json, installed by install-deps.sh's `npm ci`), bundled into $(BUILD_DIR)/web/.
web: deps
	node web/build.mjs $(BUILD_DIR)/web

build: simbody web
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD_DIR) -j $(JOBS)

demo: build
	./$(BUILD_DIR)/hydroleg run $(DEMO_SCENARIO)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# The replay page: web/'s unit tests (node's test runner), then shipped runs' replays opened in
# Debian's Chromium driven by playwright-core, offline (scripts/test-view.sh, docs/replay.md).
test-view: build
	bash scripts/install-deps.sh view
	cd web && node --test test/
	bash scripts/test-view.sh $(BUILD_DIR)

# The Python module (docs/python.md): Debian's pybind11 for Debian's python3, built in
# $(PYTHON_DIR) against a position-independent Simbody (a module is a shared object), the package
# in $(BUILD_DIR)/python/hydroleg/: PYTHONPATH=$(BUILD_DIR)/python $(PYTHON) -c 'import hydroleg'.
python: deps
	bash scripts/install-deps.sh python
	PIC=1 bash scripts/build-simbody.sh
	cmake -S . -B $(PYTHON_DIR) -DCMAKE_BUILD_TYPE=Release -DHYDROLEG_PYTHON=ON -DCMAKE_POSITION_INDEPENDENT_CODE=ON \
	  -DHYDROLEG_SIMBODY_PREFIX=$(CURDIR)/.deps/simbody-pic -DPython_EXECUTABLE=$(PYTHON) \
	  -DHYDROLEG_PYTHON_OUT=$(CURDIR)/$(BUILD_DIR)/python
	cmake --build $(PYTHON_DIR) -j $(JOBS) --target hydroleg_python

# The module's tests (pytest): its arrays against the CLI's files, threads, signals, LQR against SciPy.
# pip install . into a fresh venv (Debian's site packages seen, no package index), the package
# imported from elsewhere and run; then a wheel built and installed into a second venv (docs/python.md)
test-pip: deps
	bash scripts/install-deps.sh python
	bash scripts/test-pip.sh $(PYTHON)

test-python: python build
	cd python/tests && PYTHONPATH=$(CURDIR)/$(BUILD_DIR)/python HYDROLEG=$(CURDIR)/$(BUILD_DIR)/hydroleg \
	  HYDROLEG_SOURCE=$(CURDIR) $(PYTHON) -m pytest -q -p no:cacheprovider .

# The whole suite under AddressSanitizer + UndefinedBehaviorSanitizer (scripts/sanitize.supp
# silences leaks inside the uninstrumented Simbody only), but the published studies: `make test`
# runs them, and they run the same code as the push-recovery tests and the trials, 70 bisections over.
test-sanitize: simbody
	cmake -S . -B $(SANITIZE_DIR) -DCMAKE_BUILD_TYPE=Release -DHYDROLEG_SANITIZE=ON
	cmake --build $(SANITIZE_DIR) -j $(JOBS)
	cd $(SANITIZE_DIR) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/scripts/sanitize.supp UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS) -E '^published study '

# A one-node Slurm on localhost (as root): a sweep plan submitted with sbatch, collected, and
# compared with the in-process sweep; the daemons it starts are stopped (scripts/test-cluster.sh).
test-cluster: build
	bash scripts/install-deps.sh cluster
	bash scripts/test-cluster.sh $(BUILD_DIR)

# Speed, not a test: real-time factors of the trials and the wall-time ratio against the MuJoCo
# peer (docs/performance.md).
bench: build
	bash scripts/install-deps.sh bench
	bash scripts/bench.sh $(BUILD_DIR) $(BENCH_RUNS)

# The loader fuzzers (fuzz/), each for FUZZ_SECONDS, side by side; findings land in
# fuzz/findings/ to be kept in fuzz/regressions/ once fixed (docs/testing.md).
fuzz: simbody
	bash scripts/install-deps.sh fuzz
	cmake -S . -B $(FUZZ_DIR) -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ -DHYDROLEG_FUZZ=ON
	cmake --build $(FUZZ_DIR) -j $(JOBS)
	bash scripts/fuzz.sh $(FUZZ_DIR) $(FUZZ_SECONDS) "$(FUZZ_INPUTS)"

gallery: build
	bash scripts/gallery.sh $(BUILD_DIR)

clean:
	rm -rf $(BUILD_DIR) $(SANITIZE_DIR) $(FUZZ_DIR) $(PYTHON_DIR)
