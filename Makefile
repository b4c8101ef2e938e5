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

# The workbench on the demo project (built once, in the cache folder). Without a
# display it runs under Xvfb and saves a screenshot instead.
demo: build
	@if [ -n "$$DISPLAY" ] || [ -n "$$WAYLAND_DISPLAY" ]; then $(BUILD)/bin/chirotrack --demo; \
	else echo "no display: running under Xvfb, screenshot in $(BUILD)/demo.png"; \
	  xvfb-run -a -s "-screen 0 1920x1080x24" $(BUILD)/bin/chirotrack --demo --frame 2 --screenshot $(BUILD)/demo.png; fi

test: build
	ctest --test-dir $(BUILD) --output-on-failure

clean:
	rm -rf $(BUILD) $(BUILD).configure.log
