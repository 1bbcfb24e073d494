# Kinema: every target installs what is missing first, so a fresh Debian 12 machine needs
# nothing but `make run` or `make test`. Each target is idempotent.
SHELL := /bin/bash
.DEFAULT_GOAL := build

BUILD_DIR ?= build
BUILD_TYPE ?= RelWithDebInfo
# CI (CI=true) treats warnings as errors.
WERROR := $(if $(filter true 1 yes,$(CI)),ON,OFF)
JOBS ?= $(shell nproc)

APT_PACKAGES := cmake ninja-build g++ ccache pkg-config make \
  libglm-dev libtinygltf-dev nlohmann-json3-dev libosd-dev \
  qt6-base-dev libqt6opengl6-dev libgl-dev \
  libgtest-dev libgmock-dev libbenchmark-dev \
  xvfb xauth imagemagick libgl1-mesa-dri \
  chromium
CONFORMANCE := tests/conformance
SUDO := $(if $(filter 0,$(shell id -u)),,sudo)

.PHONY: deps deps-apt deps-npm configure build test run bench clean

deps: deps-apt deps-npm

# Debian packages: only those not installed yet; Node.js only if there is no node at all.
deps-apt:
	@missing=""; \
	for p in $(APT_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' "$$p" 2>/dev/null | grep -q "ok installed" || missing="$$missing $$p"; \
	done; \
	command -v node >/dev/null || missing="$$missing nodejs"; \
	command -v npm >/dev/null || missing="$$missing npm"; \
	if [ -n "$$missing" ]; then \
	  echo "Installing Debian packages:$$missing"; \
	  $(SUDO) apt-get -o DPkg::Lock::Timeout=600 update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get -o DPkg::Lock::Timeout=600 install -y --no-install-recommends $$missing; \
	fi

# npm packages exactly as package-lock.json records them (three.js, gltf-validator).
deps-npm: $(CONFORMANCE)/node_modules/.kinema-installed

$(CONFORMANCE)/node_modules/.kinema-installed: $(CONFORMANCE)/package-lock.json $(CONFORMANCE)/package.json | deps-apt
	cd $(CONFORMANCE) && npm ci --no-audit --no-fund
	touch $@

$(BUILD_DIR)/build.ninja: | deps-apt
	cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) -DKINEMA_WERROR=$(WERROR)

configure: $(BUILD_DIR)/build.ninja
	@grep -q "KINEMA_WERROR:BOOL=$(WERROR)" $(BUILD_DIR)/CMakeCache.txt || \
	  cmake -S . -B $(BUILD_DIR) -DKINEMA_WERROR=$(WERROR)

build: deps configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) --timeout 600

# Opens the editor on the demo; with no display, says so and shows the demo headless.
run: build
	@if [ -n "$$DISPLAY$$WAYLAND_DISPLAY" ]; then \
	  $(BUILD_DIR)/bin/kinema resources/demo.kinema; \
	else \
	  echo "No display (DISPLAY and WAYLAND_DISPLAY are empty), so the editor cannot open a window."; \
	  echo "Showing the demo headless instead; for the editor run: xvfb-run $(BUILD_DIR)/bin/kinema resources/demo.kinema"; \
	  echo; \
	  $(BUILD_DIR)/bin/kinema-cli info resources/demo.kinema; \
	  for clip in $$($(BUILD_DIR)/bin/kinema-cli info resources/demo.kinema --json | \
	      node -e 'let s="";process.stdin.on("data",d=>s+=d).on("end",()=>JSON.parse(s).clips.forEach(c=>console.log(c.name)))'); do \
	    echo; echo "sample of clip \"$$clip\" at 5 times:"; \
	    $(BUILD_DIR)/bin/kinema-cli sample resources/demo.kinema --clip "$$clip" --n 5 --json; \
	  done; \
	fi

bench: build
	$(BUILD_DIR)/bin/kinema-bench

clean:
	rm -rf $(BUILD_DIR)

# libFuzzer targets for the readers (docs/FUZZING.md), each run for FUZZ_SECONDS. Not part
# of `make test`. Installs clang-14 and its runtime only here, when missing.
FUZZ_SECONDS ?= 60
FUZZ_SEED ?=
FUZZ_DIR ?= build-fuzz
FUZZ_TARGETS ?= gltf glb kinema bvh three_json json_sax
FUZZ_APT := clang-14 libclang-rt-14-dev llvm-14
.PHONY: fuzz fuzz-build
fuzz-build:
	@missing=""; for p in $(FUZZ_APT); do \
	  dpkg-query -W -f='$${Status}' "$$p" 2>/dev/null | grep -q "ok installed" || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  $(SUDO) apt-get -o DPkg::Lock::Timeout=600 update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get -o DPkg::Lock::Timeout=600 install -y --no-install-recommends $$missing; fi
	CC=clang-14 CXX=clang++-14 cmake -S fuzz -B $(FUZZ_DIR) -G Ninja
	cmake --build $(FUZZ_DIR) -j $(JOBS)

fuzz: fuzz-build
	FUZZ_SEED=$(FUZZ_SEED) fuzz/run.sh $(FUZZ_DIR) $(FUZZ_SECONDS) $(FUZZ_TARGETS)
