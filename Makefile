# fogcal — the README's commands. `make demo` and `make test` work on a fresh Debian machine.
# Builds use the CMake presets (CMakePresets.json): Ninja, ccache, precompiled headers.
SHELL := /bin/bash
JOBS ?= $(shell nproc)
DEMO_OUT ?= fogcal-report

DEB_PACKAGES := cmake ninja-build ccache g++ make clang-format libeigen3-dev libceres-dev \
  libpagmo-dev libcli11-dev nlohmann-json3-dev libfmt-dev libtbb-dev libgtest-dev libgmock-dev \
  libbenchmark-dev gnuplot-nox chromium clang libclang-rt-14-dev

.PHONY: deps build test test-all test-sanitized test-release test-asan demo bench format format-check install clean example \
  fuzz fuzz-build fuzz-smoke fuzz-smoke-run

deps:
	@missing=""; for p in $(DEB_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "make deps: installing$$missing"; \
	  SUDO=""; [ "$$(id -u)" = 0 ] || SUDO=sudo; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing; \
	else echo "make deps: all Debian packages present"; fi

# `release` and `ci` share build/; ci adds the formatting check to the tests.
build: deps
	cmake --preset ci > /dev/null
	cmake --build --preset ci -j $(JOBS)

test-release: build
	ctest --preset ci -j $(JOBS)

test-asan: deps
	cmake --preset asan > /dev/null
	cmake --build --preset asan -j $(JOBS)
	ctest --preset asan -j $(JOBS)

# `make test` (CI): the Release suite, the installed package, and the Clang sanitizer tree -- the
# reader modules' tests under ASan + UBSan and every fuzz harness for 10 s. The whole suite under
# ASan + UBSan (GCC, a second full build) is `make test-asan`; `make test-all` is both.
# The two trees build side by side (a one-file change recompiles one unity batch per tree, each on
# one core), the example after the Release tree; then the test groups run one after another (-j 1,
# whatever -j `make test` got), each with every core.
test: deps
	$(MAKE) --no-print-directory -j 3 --output-sync=target example fuzz-build
	$(MAKE) --no-print-directory -j 1 test-release test-sanitized

test-all: test test-asan

test-sanitized: fuzz-build
	ctest --preset fuzz -j $(JOBS)
	$(MAKE) --no-print-directory fuzz-smoke-run

# libFuzzer harnesses (fuzz/, preset `fuzz`: Clang, ASan + UBSan): only the library modules the
# harnesses link, the harnesses and the tests of core, geo, model and io are built.
# `make fuzz` runs each for FUZZ_S seconds (FUZZ_PARALLEL at once) on a copy of its seed corpus;
# `make fuzz-smoke` (in `make test` through test-sanitized) for 10 s, one more at once than there
# are cores, after the run.sh self-test. Any finding fails.
FUZZ_S ?= 300
FUZZ_JOBS ?= $(JOBS)
FUZZ_PARALLEL ?= 1
fuzz-build: deps
	cmake --preset fuzz > /dev/null
	cmake --build --preset fuzz -j $(FUZZ_JOBS)

fuzz: fuzz-build
	FUZZ_PARALLEL=$(FUZZ_PARALLEL) fuzz/run.sh $(FUZZ_S) build-fuzz

fuzz-smoke: fuzz-build
	$(MAKE) --no-print-directory fuzz-smoke-run

fuzz-smoke-run:
	fuzz/selftest/run_test.sh build-fuzz
	FUZZ_PARALLEL=$$(( $(JOBS) + 1 )) fuzz/run.sh 10 build-fuzz

# Proves the exported package: install into a scratch prefix, build examples/consumer against it.
example: build
	rm -rf build/example-prefix build/example-build
	cmake --install build --prefix build/example-prefix > /dev/null
	cmake -S examples/consumer -B build/example-build -G Ninja \
	  -DCMAKE_PREFIX_PATH=$(CURDIR)/build/example-prefix > /dev/null
	cmake --build build/example-build -j $(JOBS) > /dev/null
	build/example-build/consumer

# The full reproduction takes well under two minutes on 2 cores, so the demo runs it whole;
# `fogcal reproduce --quick` is the short variant the tests use.
demo: build
	build/bin/fogcal reproduce --out $(DEMO_OUT) --force
	@echo "demo: report written to $(DEMO_OUT)/report.md"

bench: build
	cmake --build --preset ci --target fogcal_benchmarks -j $(JOBS)
	bash bench/run.sh build

format:
	clang-format -i $$(git ls-files '*.hpp' '*.cpp')

format-check:
	clang-format --dry-run -Werror $$(git ls-files '*.hpp' '*.cpp')

clean:
	rm -rf build build-asan build-fuzz
