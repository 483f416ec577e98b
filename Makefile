# One-step entry points. Every target first installs what is missing
# (packaging/install-deps.sh, quick when nothing is), then configures and builds.
PRESET ?= release
BUILD  := build/$(PRESET)
JOBS   ?= $(shell nproc)
GUI    := $(BUILD)/app/gui/intentscope

.PHONY: deps configure build run test bench fuzz package clean

deps:
	@packaging/install-deps.sh

configure: deps
	@test -f $(BUILD)/build.ninja || cmake --preset $(PRESET)

build: configure
	cmake --build --preset $(PRESET) -j $(JOBS)

run: build
	@if [ -z "$$DISPLAY" ] && [ -z "$$WAYLAND_DISPLAY" ]; then \
	  echo "make run: no display found (DISPLAY and WAYLAND_DISPLAY are unset)."; \
	  echo "Run the GUI on a virtual display instead:"; \
	  echo "  xvfb-run -a -s '-screen 0 1600x1000x24' make run"; \
	  exit 1; \
	fi
	$(GUI) $(ARGS)

# GUI tests need a GL-capable display: run the suite on a private Xvfb server.
test: build
	xvfb-run -a -s "-screen 0 1600x1000x24" ctest --preset $(PRESET) -j $(JOBS)

bench: build
	@set -e; for b in $(BUILD)/bench/bench_*; do \
	  [ -f "$$b" ] && [ -x "$$b" ] || continue; echo "== $$b"; \
	  xvfb-run -a -s "-screen 0 1600x1000x24" "$$b" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true; \
	done

# Every fuzz target (fuzz/) for FUZZ_SECONDS each, in its own clang build.
FUZZ_SECONDS ?= 60
fuzz: deps
	@test -f build/fuzz/build.ninja || cmake --preset fuzz
	cmake --build --preset fuzz -j $(JOBS)
	fuzz/run $(FUZZ_SECONDS)

# The Debian package (docs/PACKAGING.md): build/package/intentscope_<version>_amd64.deb,
# from a Release tree of its own because the installed programs look for their
# data under the prefix they were configured with (/usr here, /usr/local in
# build/release); it builds no tests or benchmarks. Compiled with Debian's
# hardening flags (dpkg-buildflags), less its -g and -O2: Release's -O3 stays.
PACKAGE_BUILD := build/package
package: deps
	@test -f $(PACKAGE_BUILD)/build.ninja || cmake -S . -B $(PACKAGE_BUILD) -G Ninja \
	  -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr \
	  -DINTENTSCOPE_BUILD_TESTS=OFF -DINTENTSCOPE_BUILD_BENCH=OFF \
	  -DCMAKE_CXX_FLAGS="$$(DEB_BUILD_MAINT_OPTIONS=hardening=+all dpkg-buildflags --get CPPFLAGS) \
	    $$(DEB_BUILD_MAINT_OPTIONS=hardening=+all dpkg-buildflags --get CXXFLAGS | sed 's/ *-g\b//; s/ *-O2\b//')" \
	  -DCMAKE_EXE_LINKER_FLAGS="$$(DEB_BUILD_MAINT_OPTIONS=hardening=+all dpkg-buildflags --get LDFLAGS)"
	cmake --build $(PACKAGE_BUILD) -j $(JOBS)
	rm -f $(PACKAGE_BUILD)/intentscope_*.deb
	cd $(PACKAGE_BUILD) && cpack -G DEB

clean:
	rm -rf build
