# Thin wrapper: `make build`, `make demo`, `make test`, `make gallery`. CMake does the real work in build/.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
DEMO_SCENARIO ?= scenarios/in_air_walking.yaml

.PHONY: deps build demo test gallery clean

deps:
	bash scripts/install-deps.sh

build: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD_DIR) -j $(JOBS)

demo: build
	./$(BUILD_DIR)/hydroleg run $(DEMO_SCENARIO)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

gallery: build
	bash scripts/gallery.sh $(BUILD_DIR)

clean:
	rm -rf $(BUILD_DIR)
