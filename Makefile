# Thin wrapper: `make build`, `make demo`, `make test`, `make test-view`, `make test-sanitize`,
# `make test-cluster`, `make fuzz`, `make gallery`. CMake does the real work in build/; the
# replay page's bundle (web/, `make web`) is built by esbuild from web/node_modules.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
DEMO_SCENARIO ?= scenarios/in_air_walking.yaml

SANITIZE_DIR ?= build-sanitize
PYTHON ?= /usr/bin/python3
FUZZ_DIR ?= build-fuzz
FUZZ_SECONDS ?= 600
FUZZ_INPUTS ?= scenario model urdf

BENCH_RUNS ?= 5
# LTO=1: Simbody and hydroleg with link-time optimisation (its own Simbody cache, 25 min instead
# of 14; the CLI and the module 10-11 % fewer instructions, every trial byte-identical;
# docs/performance.md). Each `make build` sets it, so LTO=0 (the default) goes back.
LTO ?= 0
# Ninja where it is installed (install-deps.sh installs it): it compiles across targets at once,
# where make builds one target at a time. Only a new build folder takes it; an old one keeps its own.
export CMAKE_GENERATOR ?= $(if $(shell command -v ninja),Ninja,Unix Makefiles)

.PHONY: deps simbody web build demo test test-long test-view test-python test-pip python test-sanitize test-cluster fuzz bench gallery clean

deps:
	bash scripts/install-deps.sh

# Simbody built from Debian's source with NDEBUG, static and position-independent, into a cache
# linked from .deps/simbody (once per machine, profile-guided; 14 min on 2 cores with Ninja)
simbody: deps
	HYDROLEG_LTO=$(LTO) bash scripts/build-simbody.sh

# The replay page (hydroleg view): web/'s modules with three.js and uPlot from npm (pinned by
# web/package-lock.json, installed by install-deps.sh's `npm ci`), bundled into $(BUILD_DIR)/web/.
web: deps
	node web/build.mjs $(BUILD_DIR)/web

build: simbody web
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release -DHYDROLEG_LTO=$(if $(filter 1,$(LTO)),ON,OFF)
	cmake --build $(BUILD_DIR) -j $(JOBS)

demo: build
	./$(BUILD_DIR)/hydroleg run $(DEMO_SCENARIO)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) -E '^long study '

# The studies of minutes that make test leaves out (tests/published_long.yaml; the Monte Carlos of
# docs/robustness.md and the README: 1600 runs, about 13 min on 2 cores). Not run by CI.
test-long: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) -R '^long study '

# The replay page: web/'s unit tests (node's test runner), then shipped runs' replays opened in
# Debian's Chromium driven by playwright-core, offline (scripts/test-view.sh, docs/replay.md).
test-view: build
	bash scripts/install-deps.sh view
	cd web && node --test test/
	bash scripts/test-view.sh $(BUILD_DIR)

# The Python module (docs/python.md): Debian's pybind11 for Debian's python3, built in $(BUILD_DIR)
# beside the CLI from the same objects (all position-independent, as is our Simbody), the package
# in $(BUILD_DIR)/python/hydroleg/: PYTHONPATH=$(BUILD_DIR)/python $(PYTHON) -c 'import hydroleg'.
python: build
	bash scripts/install-deps.sh python
	cmake -S . -B $(BUILD_DIR) -DHYDROLEG_PYTHON=ON -DPython_EXECUTABLE=$(PYTHON) \
	  -DHYDROLEG_PYTHON_OUT=$(CURDIR)/$(BUILD_DIR)/python
	cmake --build $(BUILD_DIR) -j $(JOBS) --target hydroleg_python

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
# silences leaks inside the uninstrumented Simbody only), shortened where `make test` runs the
# whole thing: not the published studies (they run the same code as the push-recovery tests and
# the trials, 70 bisections over) nor the standing MIMO design's output-feedback descent (85 s
# here; test_output_feedback.cpp's descents run), and the trials' integrator-convergence runs cover
# their settle phase and 2 s of motion (HYDROLEG_TEST_TRIAL_SECONDS, tests/test_trials.cpp); the
# realistic trials' convergence runs are left to make test (RK-Merson at 1e-6 through noise: 13 s).
test-sanitize: simbody
	cmake -S . -B $(SANITIZE_DIR) -DCMAKE_BUILD_TYPE=Release -DHYDROLEG_SANITIZE=ON
	cmake --build $(SANITIZE_DIR) -j $(JOBS)
	cd $(SANITIZE_DIR) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/scripts/sanitize.supp UBSAN_OPTIONS=print_stacktrace=1 \
	  HYDROLEG_TEST_TRIAL_SECONDS=2 \
	  ctest --output-on-failure -j $(JOBS) -E '^(published study |long study |realistic convergence: |MIMO designs, standing: output feedback)'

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
	rm -rf $(BUILD_DIR) $(SANITIZE_DIR) $(FUZZ_DIR)
