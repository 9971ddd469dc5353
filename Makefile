# The two README commands. Everything else is plain CMake under build/.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
# ccache (when installed) then hashes paths relative to the checkout, so clones elsewhere reuse
# each other's objects.
export CCACHE_BASEDIR ?= $(CURDIR)

.PHONY: render test regress deps configure build sanitize fuzz fuzz-configure sanitize-ci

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

# Every test under AddressSanitizer, LeakSanitizer and UBSan, built into build-sanitize/ at -O1
# with debug information and assertions (the test suite stays within a few minutes); any
# report fails the test. The leaks suppressed (fuzz/lsan.supp) are inside libraries.
SANITIZE_DIR ?= build-sanitize
SANITIZER_ENV = ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:abort_on_error=1 \
  LSAN_OPTIONS=suppressions=$(CURDIR)/fuzz/lsan.supp
sanitize: deps
	cmake -S . -B $(SANITIZE_DIR) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
	  -DENTROPIC_SANITIZE=ON $(CMAKE_FLAGS)
	$(SANITIZER_ENV) cmake --build $(SANITIZE_DIR) -j $(JOBS)
	cd $(SANITIZE_DIR) && $(SANITIZER_ENV) ctest --output-on-failure -j $(JOBS)

# The libFuzzer targets (fuzz/) built with clang, AddressSanitizer and UBSan into build-fuzz/
# (-O1 -gline-tables-only, OSS-Fuzz's default flags), each run for FUZZ_SECONDS (default 60) or
# until FUZZ_RUNS executions (default: no limit), whichever comes first.
FUZZ_DIR ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_RUNS ?= 0
FUZZ_TARGETS = fuzz_pbrt_parser fuzz_mgf_reader fuzz_ply_reader fuzz_image_reader fuzz_diff_metrics
# The modules whose unit tests CI runs under the sanitizers: every module (lights, materials,
# integrators and radiosity, the slowest, take about 6.4 CPU-minutes of it). The end-to-end
# tests (whole renders by the entropic binary) run sanitized only in `make sanitize`.
CI_SANITIZED_MODULES = core parser mgf shapes image textures media criteria samplers filters \
  cameras film scene builder regress complexity cmd lights materials integrators radiosity
space := $(subst ,, )
fuzz-configure:
	bash scripts/install-deps.sh --fuzz
	CXX=clang++ cmake -S . -B $(FUZZ_DIR) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DENTROPIC_FUZZ=ON $(CMAKE_FLAGS)

fuzz: fuzz-configure
	cmake --build $(FUZZ_DIR) -j $(JOBS) --target $(FUZZ_TARGETS)
	bash scripts/run-fuzzers.sh $(FUZZ_DIR) $(FUZZ_SECONDS) $(FUZZ_RUNS)

# CI's sanitizer pass (README "Sanitizers and CI"): in build-fuzz/, under ASan, LSan and UBSan,
# the unit tests of CI_SANITIZED_MODULES, the bad-input suite run with a sanitized entropic, and
# a smoke run of every fuzz target: its seed corpus (every scene, mesh, image and bad-input file
# under scenes/, test/ and fuzz/seeds/) replayed, then mutated from a fixed seed for a fixed
# number of executions (about 20 s each on one core; the image reader is 100 times slower an
# input), so that the same code always meets the same inputs. Longer fuzzing is `make fuzz`.
sanitize-ci: fuzz-configure
	$(SANITIZER_ENV) cmake --build $(FUZZ_DIR) -j $(JOBS) --target $(FUZZ_TARGETS) \
	  $(addprefix test_,$(CI_SANITIZED_MODULES)) entropic test_bad_input
	cd $(FUZZ_DIR) && $(SANITIZER_ENV) ctest --output-on-failure -j $(JOBS) \
	  -L '^($(subst $(space),|,$(CI_SANITIZED_MODULES) bad-input))$$'
	FUZZ_SEED=1 TARGETS="pbrt_parser ply_reader" bash scripts/run-fuzzers.sh $(FUZZ_DIR) 600 200000
	FUZZ_SEED=1 TARGETS="mgf_reader diff_metrics" bash scripts/run-fuzzers.sh $(FUZZ_DIR) 600 20000
	FUZZ_SEED=1 TARGETS=image_reader bash scripts/run-fuzzers.sh $(FUZZ_DIR) 600 3000
