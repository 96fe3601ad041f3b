# The README's commands: `make demo` and `make test` (plus sanitize, bench, docs, clean).
# Every target installs the Debian packages it needs first (scripts/install-deps.sh).
# Build directories can be moved, e.g. `make test BUILD=build-mine`.

BUILD ?= build
ASAN_BUILD ?= build-asan
BENCH_BUILD ?= build-bench
JOBS ?= 2
CMAKE ?= cmake
CTEST ?= ctest
CMAKE_ARGS ?=
DEMO_OUT ?= linea-demo
# The CLI target linea_cli has OUTPUT_NAME linea.
CLI = $(BUILD)/src/cli/linea

CONFIGURE = $(CMAKE) -S . $(CMAKE_ARGS)
BUILD_ALL = $(CMAKE) --build

.PHONY: all deps demo test sanitize bench docs clean

all: test

deps:
	scripts/install-deps.sh

demo: deps
	$(CONFIGURE) -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	$(BUILD_ALL) $(BUILD) -j$(JOBS)
	$(CLI) demo --out $(DEMO_OUT)

test: deps
	$(CONFIGURE) -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	$(BUILD_ALL) $(BUILD) -j$(JOBS)
	$(CTEST) --test-dir $(BUILD) --output-on-failure -j$(JOBS)

# The same suite under AddressSanitizer + UndefinedBehaviorSanitizer.
sanitize: deps
	$(CONFIGURE) -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLINEA_SANITIZE=ON
	$(BUILD_ALL) $(ASAN_BUILD) -j$(JOBS)
	UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  $(CTEST) --test-dir $(ASAN_BUILD) --output-on-failure -j$(JOBS)

# Google Benchmark programs (tests/bench), built by the `benchmarks` target.
bench: deps
	$(CONFIGURE) -B $(BENCH_BUILD) -DCMAKE_BUILD_TYPE=Release -DLINEA_BUILD_BENCHMARKS=ON
	if $(BUILD_ALL) $(BENCH_BUILD) --target help | grep -qw benchmarks; then \
	  $(BUILD_ALL) $(BENCH_BUILD) --target benchmarks -j$(JOBS); \
	else \
	  $(BUILD_ALL) $(BENCH_BUILD) -j$(JOBS); \
	fi
	@set -e; found=0; \
	for bench in $(BENCH_BUILD)/tests/bench/bench_*; do \
	  if [ -f "$$bench" ] && [ -x "$$bench" ]; then \
	    found=1; echo "== $$bench"; "$$bench"; \
	  fi; \
	done; \
	if [ $$found -eq 0 ]; then echo "no benchmark in $(BENCH_BUILD)/tests/bench"; exit 1; fi

# The Doxygen reference of include/linea/linea.h, in $(BUILD)/docs/reference/html.
docs: deps
	$(CONFIGURE) -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DLINEA_BUILD_DOCS=ON
	$(BUILD_ALL) $(BUILD) --target docs

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(BENCH_BUILD) $(DEMO_OUT)
