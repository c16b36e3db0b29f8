# Roomwise: the two commands a new user needs are `make run` and `make test`.
BUILD_DIR ?= build
BUILD_TYPE ?= RelWithDebInfo
JOBS ?= $(shell nproc)
ROBOTS ?= 4
SPEED ?= 60
VDA5050 ?= 0
CMAKE_FLAGS ?=
FUZZ_TIME ?= 300
FUZZ_DIR ?= $(BUILD_DIR)/fuzz

.PHONY: all deps configure build test test-unit test-pg test-e2e test-fuzz fuzz run bench clean

all: build

deps:
	@scripts/install-deps

$(BUILD_DIR)/build.ninja:
	cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) $(CMAKE_FLAGS)

configure: deps $(BUILD_DIR)/build.ninja

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) --timeout 600

test-unit: build
	cd $(BUILD_DIR) && ctest --output-on-failure -L unit -j $(JOBS)

test-pg: build
	cd $(BUILD_DIR) && ctest --output-on-failure -L pg

test-e2e: build
	cd $(BUILD_DIR) && ctest --output-on-failure -L e2e

test-fuzz: build
	cd $(BUILD_DIR) && ctest --output-on-failure -L fuzz

# Longer fuzzing: every target for FUZZ_TIME seconds (tests/fuzz/run.sh; FUZZ_TARGETS to pick).
fuzz: deps
	tests/fuzz/run.sh $(FUZZ_DIR) $(FUZZ_TIME) $(FUZZ_TARGETS)

.PHONY: test-containers
test-containers:
	docker/test.sh

run: build
	scripts/run-fleet --build-dir $(BUILD_DIR) --robots $(ROBOTS) --speed $(SPEED) \
	  $(if $(filter-out 0,$(VDA5050)),--vda5050 $(if $(filter 1,$(VDA5050)),3,$(VDA5050)))

bench: build
	cmake --build $(BUILD_DIR) --target bench

clean:
	rm -rf $(BUILD_DIR)
