# The README's commands: `make demo` and `make test` (plus sanitize, bench, docs, clean).
# Every target installs the Debian packages it needs first (scripts/install-deps.sh).
# Build directories can be moved, e.g. `make test BUILD=build-mine`.

BUILD ?= build
ASAN_BUILD ?= build-asan
BENCH_BUILD ?= build-bench
FUZZ_BUILD ?= build-fuzz
TSAN_BUILD ?= build-tsan
FUZZ_SECONDS ?= 60
FUZZ_TARGETS ?= obj ply off bspline model capi_calls cli_args
JOBS ?= 2
CMAKE ?= cmake
CTEST ?= ctest
CMAKE_ARGS ?=
DEMO_OUT ?= linea-demo
# The CLI target linea_cli has OUTPUT_NAME linea.
CLI = $(BUILD)/src/cli/linea

# ccache keys on paths relative to the checkout, so every clone (CI's among them)
# reuses the objects an earlier build of the same sources left in the cache;
# without the directory in the key, the debug builds (sanitizers) hit too.
export CCACHE_BASEDIR ?= $(CURDIR)
export CCACHE_NOHASHDIR ?= 1

CONFIGURE = $(CMAKE) -S . $(CMAKE_ARGS)
BUILD_ALL = $(CMAKE) --build

.PHONY: all deps demo test sanitize fuzz tsan bench docs clean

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

# The libFuzzer targets of tests/fuzz (clang, ASan+UBSan), each run FUZZ_SECONDS seconds from
# its seed corpus; new inputs go to $(FUZZ_BUILD)/corpus/TARGET, crashes to $(FUZZ_BUILD)/crash-TARGET-*.
# liblinea.so takes clang's shared ASan runtime, loaded after libstdc++: hence verify_asan_link_order=0.
fuzz: deps
	CC=clang CXX=clang++ $(CONFIGURE) -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DLINEA_FUZZ=ON -DLINEA_BUILD_TESTS=OFF -DLINEA_BUILD_DOCS=OFF
	$(BUILD_ALL) $(FUZZ_BUILD) -j$(JOBS)
	@set -e; for target in $(FUZZ_TARGETS); do \
	  corpus=$(FUZZ_BUILD)/corpus/$$target; log=$(FUZZ_BUILD)/fuzz-$$target.log; \
	  mkdir -p $$corpus; \
	  echo "== fuzz_$$target: $(FUZZ_SECONDS) s"; \
	  if ! ASAN_OPTIONS=verify_asan_link_order=0 UBSAN_OPTIONS=print_stacktrace=1 \
	       $(FUZZ_BUILD)/tests/fuzz/fuzz_$$target -max_total_time=$(FUZZ_SECONDS) \
	       -print_final_stats=1 -artifact_prefix=$(FUZZ_BUILD)/crash-$$target- \
	       $$corpus $(FUZZ_BUILD)/tests/fuzz/seeds/$$target > $$log 2>&1; then \
	    tail -n 40 $$log; echo "fuzz_$$target: crashed (input in $(FUZZ_BUILD)/crash-$$target-*)"; exit 1; \
	  fi; \
	  grep -E "^(Done|stat::number_of_executed_units|stat::peak_rss_mb)" $$log; \
	done

# The same suite under ThreadSanitizer (the threads test among it); Python preloads the runtime.
tsan: deps
	$(CONFIGURE) -B $(TSAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DLINEA_TSAN=ON -DLINEA_BUILD_DOCS=OFF
	$(BUILD_ALL) $(TSAN_BUILD) -j$(JOBS)
	TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
	  $(CTEST) --test-dir $(TSAN_BUILD) --output-on-failure -j$(JOBS)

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
