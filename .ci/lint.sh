#!/usr/bin/env bash
# `make lint`: clang-tidy-14 with the checked-in .clang-tidy on every translation unit of sotp's own
# sources in BUILD_DIR's compile_commands.json. Exit status non-zero on any finding.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build}
jobs=${2:-$(nproc)}
db="$build_dir/compile_commands.json"
if [ ! -f "$db" ]; then
  echo "lint: $db is missing; configure with CMake first (make build)" >&2
  exit 2
fi
# Only the project's sources: the regex is matched against the absolute file names in the database.
root=$(pwd)
start=$(date +%s)
run-clang-tidy-14 -p "$build_dir" -j "$jobs" -quiet "^$root/(core|transcription|solvers|models|recipes|examples|benchmarks|tests|python)/.*\.cc$" \
  > "$build_dir/lint.log" 2>&1 || status=$?
status=${status:-0}
grep -E "(warning|error):" "$build_dir/lint.log" | sort -u || true
echo "lint: clang-tidy finished in $(( $(date +%s) - start )) s, status $status (full log: $build_dir/lint.log)"
exit "$status"
