# The two README commands. Everything else is plain CMake under build/.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
# ccache (when installed) then hashes paths relative to the checkout, so clones elsewhere reuse
# each other's objects.
export CCACHE_BASEDIR ?= $(CURDIR)

.PHONY: render test regress deps configure build fuzz

render: build
	$(BUILD_DIR)/entropic render scenes/cornell-box/scene.pbrt --outfile cornell-box.exr --outfile cornell-box.png

# Everything but the whole regression suite (its fast subset is in).
test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) -LE regression-full

# The whole regression suite over scenes/, with its report in regress-report/index.html.
regress: build
	$(BUILD_DIR)/entropic regress test/regression/suite.toml --report regress-report

deps:
	bash scripts/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

# The libFuzzer targets (fuzz/) built with clang, AddressSanitizer and UBSan into build-fuzz/,
# each run for FUZZ_SECONDS (default 60).
FUZZ_SECONDS ?= 60
fuzz:
	bash scripts/install-deps.sh --fuzz
	CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DENTROPIC_FUZZ=ON
	cmake --build build-fuzz -j $(JOBS) --target fuzz_pbrt_parser fuzz_mgf_reader fuzz_ply_reader \
	  fuzz_image_reader fuzz_diff_metrics
	bash scripts/run-fuzzers.sh build-fuzz $(FUZZ_SECONDS)
