# haff: thin entry points over CMake. `make figures` and `make test` do everything, including
# installing missing Debian packages (scripts/install-deps.sh) and configuring build/.

BUILD_DIR  ?= build
ASAN_DIR   ?= build-asan
BUILD_TYPE ?= Release
SCALE      ?= quick
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_ARGS ?=
TIER       ?= standard

.PHONY: all deps configure build test test-asan bench validate validate-full figures docs format clean help

all: build

help:
	@echo "make figures [SCALE=quick|medium|paper]  rebuild the paper's figures (out/figures/)"
	@echo "make test                                 unit, statistical and quick validation tests"
	@echo "make docs                                 the documentation site (out/docs/html/index.html)"
	@echo "make deps | build | bench | validate | test-asan | format | clean"

deps:
	@scripts/install-deps.sh

# Configuring again is cheap and picks up a changed option or a failed earlier attempt.
configure: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) $(CMAKE_ARGS)

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# AddressSanitizer + UndefinedBehaviorSanitizer build of everything; runs the unit and app tests
# (the statistical and validation tiers are physics, already covered by `make test`).
test-asan: deps
	cmake -S . -B $(ASAN_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHAFF_SANITIZE=ON $(CMAKE_ARGS)
	cmake --build $(ASAN_DIR) -j $(JOBS)
	cd $(ASAN_DIR) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS) -LE "statistical|validation"

bench: build
	scripts/bench.sh $(BUILD_DIR)

validate: build
	scripts/validate.sh $(BUILD_DIR) $(TIER)

validate-full:
	$(MAKE) validate TIER=full

figures: build
	scripts/figures.sh $(BUILD_DIR) $(SCALE)

# HTML with Sphinx and MyST: the guides, the generated references, the Python API, the gallery.
docs: build
	scripts/docs.sh $(BUILD_DIR) out/docs

format:
	git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

clean:
	rm -rf $(BUILD_DIR) $(ASAN_DIR)
