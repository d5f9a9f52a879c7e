# The two commands of the README: `make demo` and `make test`; `make bench` for speed.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all deps configure build test sanitize demo bench embedded fuzz clean format format-check tidy

all: build

deps:
	@bash tools/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) >/dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# Every test under ASan + LSan + UBSan (the asan preset in build-asan, tools/sanitize.sh): any
# report fails; third-party ones are suppressed by tools/sanitizers/, each entry explained.
sanitize: deps
	@JOBS=$(JOBS) bash tools/sanitize.sh

demo: build
	@bash tools/demo.sh $(BUILD_DIR)

bench: build
	@$(BUILD_DIR)/bench/mdock_bench --benchmark_counters_tabular=true

# The child's computer for its boards, tested under emulation (tools/embedded.sh).
embedded: build
	@JOBS=$(JOBS) bash tools/embedded.sh $(BUILD_DIR)

# libFuzzer on every fuzz target (tests/fuzz), SECONDS each (tools/fuzz.sh).
SECONDS ?= 60
fuzz: deps
	@JOBS=$(JOBS) bash tools/fuzz.sh $(SECONDS)

clean:
	@rm -rf $(BUILD_DIR) build-aarch64 build-asan build-fuzz out

# The project's formatting (.clang-format); CI runs format-check.
SOURCES = $(shell git ls-files '*.cpp' '*.hpp' '*.h')
format: deps
	@clang-format -i $(SOURCES)

format-check: deps
	@clang-format --dry-run --Werror $(SOURCES) && echo "format-check: $(words $(SOURCES)) files formatted as .clang-format says"

# clang-tidy with .clang-tidy's checks over the core, the robots and their configuration
# and transport (what a robot's computer runs).
tidy: configure
	@run-clang-tidy -quiet -p $(BUILD_DIR) '$(CURDIR)/src/(vision|geometry|control|robot|camera|config|transport)/' \
	  >$(BUILD_DIR)/tidy.log 2>&1 && echo "tidy: clean" || { grep -E "(error|warning): " $(BUILD_DIR)/tidy.log; exit 1; }
