# Makefile: the front door. `make` installs missing Debian packages, configures and
# builds into build/ (executable build/furlab); `make test` runs the whole suite;
# `make run` starts furlab; `make test-sanitize` runs the suite under ASan + UBSan.
JOBS ?= $(shell nproc)
BUILD_TYPE ?= RelWithDebInfo

.PHONY: all deps build test run test-sanitize bench clean

all: build

deps:
	@scripts/install-deps

build: deps
	@cmake -S . -B build -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) -DBUILD_TESTING=ON > build.cmake.log 2>&1 || (cat build.cmake.log; exit 1)
	@MAKEFLAGS= cmake --build build -j$(JOBS)

test: build
	cd build && ctest --output-on-failure -j$(JOBS)

# The editor; on a machine without a display, the default look rendered headless to
# furlab.png (scripts/run says which it did).
run: build
	@scripts/run

test-sanitize: deps
	@cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Debug -DBUILD_TESTING=ON -DFURLAB_SANITIZE=ON > build-sanitize.cmake.log 2>&1 || (cat build-sanitize.cmake.log; exit 1)
	@MAKEFLAGS= cmake --build build-sanitize -j$(JOBS)
	cd build-sanitize && FURLAB_RELOAD_CYCLES=200 ctest --output-on-failure -j$(JOBS)

bench: build
	build/furlab bench --size 640x480 --set shells=30

clean:
	rm -rf build build-sanitize build.cmake.log build-sanitize.cmake.log
