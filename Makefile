# The two README commands. Everything else is plain CMake under build/.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
# ccache (when installed) then hashes paths relative to the checkout, so clones elsewhere reuse
# each other's objects.
export CCACHE_BASEDIR ?= $(CURDIR)

.PHONY: render test deps configure build

render: build
	$(BUILD_DIR)/entropic render scenes/cornell-box/scene.pbrt --outfile cornell-box.exr --outfile cornell-box.png

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

deps:
	bash scripts/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)
