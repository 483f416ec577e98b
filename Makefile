# One-step entry points. Every target first installs what is missing
# (packaging/install-deps.sh, quick when nothing is), then configures and builds.
PRESET ?= release
BUILD  := build/$(PRESET)
JOBS   ?= $(shell nproc)
GUI    := $(BUILD)/app/gui/intentscope

.PHONY: deps configure build run test bench clean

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

clean:
	rm -rf build
