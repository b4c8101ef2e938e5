# The two commands of the README: `make demo` and `make test`.
# Both install missing Debian packages first (scripts/install-deps.sh), then build.
BUILD ?= build
CMAKE_FLAGS ?=

.PHONY: demo test build deps clean

deps:
	@scripts/install-deps.sh

build: deps
	@cmake -S . -B $(BUILD) -G Ninja $(CMAKE_FLAGS) > $(BUILD).configure.log 2>&1 || { cat $(BUILD).configure.log; exit 1; }
	@cmake --build $(BUILD)

demo: build
	$(BUILD)/bin/chiro demo --out $(BUILD)/demo

test: build
	ctest --test-dir $(BUILD) --output-on-failure

clean:
	rm -rf $(BUILD) $(BUILD).configure.log
