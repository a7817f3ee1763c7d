# sotp: the two commands are `make run` and `make test`; both install what is missing first.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CONFIG ?= examples/rocr6_circle.yaml
OUT ?= out/rocr6_circle

.PHONY: all deps dev-deps build run test bench clean format format-check lint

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
	$(BUILD_DIR)/recipes/sotp plan $(CONFIG) --out $(OUT)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

bench: build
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

lint: dev-deps build
	@./.ci/lint.sh $(BUILD_DIR) $(LINT_JOBS)

clean:
	rm -rf $(BUILD_DIR)
