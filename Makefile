# Thin wrapper: `make build`, `make demo`, `make test`. CMake does the real work in build/.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
DEMO_SCENARIO ?= scenarios/in_air_walking.yaml

.PHONY: deps build demo test clean

deps:
	bash scripts/install-deps.sh

build: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD_DIR) -j $(JOBS)

demo: build
	./$(BUILD_DIR)/hydroleg run $(DEMO_SCENARIO)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

clean:
	rm -rf $(BUILD_DIR)
