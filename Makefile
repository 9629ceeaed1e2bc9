# The two commands of the README, and the steps they share.
#   make run    install what is missing, build (Release), run the paper's case 1
#   make test   install what is missing, build (Release), run the test suite
BUILD ?= build
JOBS ?= 2
OUT ?= out/case1

.PHONY: run test deps build bench clean

run: build
	$(BUILD)/bin/gig run -o $(OUT)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

deps:
	bash .ci/install-deps

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j $(JOBS)

bench: build
	set -e; for b in $(BUILD)/bin/gig_bench*; do echo "== $$b"; $$b; done

clean:
	rm -rf $(BUILD)
