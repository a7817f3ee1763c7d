# sotp: the two commands are `make run` and `make test`; both install what is missing first.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CONFIG ?= examples/rocr6_circle.yaml
OUT ?= out/rocr6_circle

SANITIZE_DIR ?= build-sanitize
FUZZ_DIR ?= build-fuzz
FUZZ_SECONDS ?= 60
LAUNCHER := $(if $(shell command -v ccache),-DCMAKE_CXX_COMPILER_LAUNCHER=ccache,)

.PHONY: all deps dev-deps build run test bench clean format format-check lint sanitize fuzz

all: build

deps:
	@./.ci/install-deps.sh

# Extra CMake arguments for the first configure, e.g. CMAKE_ARGS=-DSOTP_WERROR=ON (what CI uses).
CMAKE_ARGS ?=

$(BUILD_DIR)/CMakeCache.txt:
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_ARGS)

build: deps $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j $(JOBS)

run: build
	$(BUILD_DIR)/bin/sotp plan $(CONFIG) --out $(OUT)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

bench: build
	cmake --build $(BUILD_DIR) -j $(JOBS) --target sotp_benchmarks
	@./benchmarks/run_all.sh $(BUILD_DIR)

# Development checks (README "Development"): one format, clang-tidy, and CI's warnings-as-errors.
# They install their own tools (clang-format-14, clang-tidy-14) through .ci/install-deps.sh --dev.
SOURCES = $(shell git ls-files '*.cc' '*.h')
CLANG_FORMAT ?= clang-format-14
LINT_JOBS ?= $(JOBS)

dev-deps:
	@./.ci/install-deps.sh --dev

format: dev-deps
	@$(CLANG_FORMAT) -i $(SOURCES)

format-check: dev-deps
	@$(CLANG_FORMAT) --dry-run --Werror $(SOURCES) && echo "format-check: $(words $(SOURCES)) files formatted"

# make lint needs only a configured build (compile_commands.json), no compiled objects.
lint: dev-deps $(BUILD_DIR)/CMakeCache.txt
	@./.ci/lint.sh $(BUILD_DIR) $(LINT_JOBS)

# The whole tree and its tests with AddressSanitizer + UndefinedBehaviorSanitizer (any report
# fails the test that made it), in its own build folder; README.md "Sanitizers".
sanitize: deps
	cmake -S . -B $(SANITIZE_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DSOTP_SANITIZE=ON $(LAUNCHER)
	cmake --build $(SANITIZE_DIR) -j $(JOBS)
	cd $(SANITIZE_DIR) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ctest --output-on-failure -j $(JOBS)

# libFuzzer on the config validation of plan and solve (tests/fuzz) for FUZZ_SECONDS, seeded
# from examples/ and tests/fuzz/seeds; README.md "Sanitizers and fuzzing". The Release build
# is installed into FUZZ_DIR/prefix and the fuzzer, a project of its own, built against it with
# clang-14 (Debian's clang-14 and libclang-rt-14-dev, installed here when missing).
fuzz: build
	@dpkg-query -W -f='$${Status}\n' clang-14 libclang-rt-14-dev 2>/dev/null | \
	  grep -c "ok installed" | grep -q 2 || \
	  ($$( [ "$$(id -u)" -eq 0 ] || echo sudo ) apt-get install -y -qq --no-install-recommends \
	  clang-14 libclang-rt-14-dev)
	cmake --install $(BUILD_DIR) --prefix $(abspath $(FUZZ_DIR))/prefix > /dev/null
	cmake -S tests/fuzz -B $(FUZZ_DIR)/build -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_CXX_COMPILER=clang++-14 \
	  -DCMAKE_PREFIX_PATH=$(abspath $(FUZZ_DIR))/prefix -DSOTP_SOURCE_DIR=$(CURDIR) $(LAUNCHER)
	cmake --build $(FUZZ_DIR)/build -j $(JOBS)
	mkdir -p $(FUZZ_DIR)/corpus $(FUZZ_DIR)/crashes
	UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 $(FUZZ_DIR)/build/sotp_config_fuzzer \
	  -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=2048 -max_len=4096 \
	  -artifact_prefix=$(abspath $(FUZZ_DIR))/crashes/ -print_final_stats=1 \
	  $(FUZZ_DIR)/corpus examples tests/fuzz/seeds

clean:
	rm -rf $(BUILD_DIR)
