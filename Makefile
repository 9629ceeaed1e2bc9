# The two commands of the README, and the steps they share.
#   make run    install what gig needs, build gig and its plugins (Release), run the paper's case 1
#   make test   install what the tests need too, build everything (Release), run the test suite
# and, for reliability (docs/reliability.md):
#   make test-sanitize  the whole suite built with ASan and UBSan, in build-asan
#   make test-tsan      the native numerics lock test under ThreadSanitizer, in build-tsan
#   make test-memcheck  the paper's cases with every jammer under valgrind memcheck (the build of make test)
#   make fuzz           each libFuzzer target for FUZZ_SECONDS, built with clang in build-fuzz
BUILD ?= build
JOBS ?= 2
OUT ?= out/case1
# Unity builds compile each target's sources together in batches: a fresh build
# takes about half the compiler time (docs/performance.md, "Set-up and test
# time"). UNITY=OFF builds file by file, which rebuilds less after an edit.
UNITY ?= ON
UNITY_CMAKE = -DCMAKE_UNITY_BUILD=$(UNITY)
# Two sources of one target must not keep the same file-local name in a unity
# build (a compile error, or a silent overload): cmake/unity_clashes.py names them.
UNITY_CHECK = if [ "$(UNITY)" = ON ]; then python3 cmake/unity_clashes.py $(1); fi
# A new build folder is configured for Ninja, which keeps both cores busy to
# the end of a build (with Makefiles, a target's sources wait until the
# targets it links are built); a folder configured before keeps its generator.
GENERATOR = $(if $(wildcard $(1)/CMakeCache.txt),,-G Ninja)

.PHONY: run test deps deps-run build bench clean test-sanitize test-tsan test-memcheck fuzz

# Only what the run needs: gig_runtime is the gig program and every plugin
# (with what they link), not the tests, benchmarks or the Python module.
run: deps-run
	cmake -S . -B $(BUILD) $(call GENERATOR,$(BUILD)) -DCMAKE_BUILD_TYPE=Release $(UNITY_CMAKE)
	cmake --build $(BUILD) -j $(JOBS) --target gig_runtime
	$(BUILD)/bin/gig run -o $(OUT)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# The packages of make run, and those and the tests' (Chromium, pytest, ...).
deps-run:
	bash .ci/install-deps run

deps:
	bash .ci/install-deps test

build: deps
	cmake -S . -B $(BUILD) $(call GENERATOR,$(BUILD)) -DCMAKE_BUILD_TYPE=Release $(UNITY_CMAKE)
	$(call UNITY_CHECK,$(BUILD))
	cmake --build $(BUILD) -j $(JOBS)

bench: build
	set -e; for b in $(BUILD)/bin/gig_bench*; do echo "== $$b"; $$b; done

# Sanitizer builds: their own folders, no benchmarks, optimised at -O1 with
# debug information (see GIG_SANITIZE in CMakeLists.txt).
ASAN_BUILD ?= build-asan
TSAN_BUILD ?= build-tsan
SANITIZER_CMAKE = -DCMAKE_BUILD_TYPE=None -DGIG_BUILD_BENCH=OFF

test-sanitize: deps
	cmake -S . -B $(ASAN_BUILD) $(call GENERATOR,$(ASAN_BUILD)) $(SANITIZER_CMAKE) $(UNITY_CMAKE) -DGIG_SANITIZE=address,undefined
	$(call UNITY_CHECK,$(ASAN_BUILD))
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1 \
	  LSAN_OPTIONS=use_tls=0:print_suppressions=0:suppressions=$(CURDIR)/tests/sanitizers/lsan.supp \
	  ctest --test-dir $(ASAN_BUILD) --output-on-failure -j $(JOBS)

test-tsan: deps
	cmake -S . -B $(TSAN_BUILD) $(SANITIZER_CMAKE) -DGIG_SANITIZE=thread
	cmake --build $(TSAN_BUILD) -j $(JOBS) --target gig_native_tests
	TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
	  ctest --test-dir $(TSAN_BUILD) --output-on-failure -R '^NativeNumerics'

# valgrind memcheck (reads of uninitialised memory, which ASan cannot see):
# each paper case for MEMCHECK_STEPS steps with every jammer (tests/memcheck).
MEMCHECK_STEPS ?= 3
test-memcheck: build
	bash tests/memcheck/run.sh $(BUILD) $(MEMCHECK_STEPS)

# Fuzzing with libFuzzer (clang-14): the tree with coverage, ASan and UBSan.
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60

fuzz: deps
	@command -v clang++-14 >/dev/null && [ -f /usr/lib/llvm-14/lib/libFuzzer.a ] || { echo "make fuzz needs clang-14:" \
	  "apt-get install clang-14 libfuzzer-14-dev libclang-rt-14-dev"; exit 1; }
	cmake -S . -B $(FUZZ_BUILD) $(SANITIZER_CMAKE) -DGIG_SANITIZE=address,undefined \
	  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 -DGIG_BUILD_FUZZERS=ON -DGIG_BUILD_TESTS=OFF
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target gig_fuzz_config gig_fuzz_run_json
	bash fuzz/run.sh $(FUZZ_BUILD) $(FUZZ_SECONDS)

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(TSAN_BUILD) $(FUZZ_BUILD)
