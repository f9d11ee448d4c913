# Thin wrapper: the two commands of the README, plus the benchmark.
# Everything real lives in CMake (CMakeLists.txt) and .ci/setup.sh.
.PHONY: run test build bench setup clean demo

BUILD ?= build
ASAN_BUILD ?= build-asan
JOBS ?= $(shell nproc)
PY := .venv/bin/python

setup:
	@bash .ci/setup.sh

build: setup
	@cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DC30_WERROR=ON > /dev/null
	@cmake --build $(BUILD) -j $(JOBS)

# The main job: the default SCARA DSP-in-the-loop experiment (adaptive, 5 kg, trajectory A).
EXPERIMENT ?= host/experiments/scara_adaptive_5kg.toml
run: build
	@$(BUILD)/bin/c30lab run $(EXPERIMENT) -o runs/$(basename $(notdir $(EXPERIMENT)))

# The toolchain tour: c30float and a FIR filter assembled, run and profiled.
demo: build
	@bash .ci/demo.sh $(BUILD)/bin $(BUILD)/demo

# Every test: unit and property tests (ctest), the same under ASan+UBSan, then pytest.
test: build
	@cmake -S . -B $(ASAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DC30_SANITIZE=ON -DC30_WERROR=ON > /dev/null
	@cmake --build $(ASAN_BUILD) -j $(JOBS)
	@echo "== ctest under ASan+UBSan (property tests with fewer operands)"
	@C30_PROPERTY_ITERATIONS=20000 ctest --test-dir $(ASAN_BUILD) -j $(JOBS) --output-on-failure
	@echo "== pytest"
	@C30_BIN=$(abspath $(BUILD))/bin $(PY) -m pytest -q tests/py
	@echo "== ctest"
	@ctest --test-dir $(BUILD) -j $(JOBS) --output-on-failure

bench: build
	@cmake --build $(BUILD) --target bench

clean:
	rm -rf $(BUILD) $(ASAN_BUILD)
