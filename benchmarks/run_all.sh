#!/usr/bin/env bash
# Runs every benchmark program of a build: `benchmarks/run_all.sh [BUILD_DIR]` (default build),
# as `make bench` does. A benchmark is an executable under BUILD_DIR/benchmarks whose name ends
# in _bench, or one listed (path relative to BUILD_DIR/benchmarks, one per line, # comments) in
# benchmarks/extra_benchmarks.txt. Each one's output goes to the terminal and to
# BUILD_DIR/benchmarks/results/NAME.md. Then `sotp bench examples/bench_transcriptions.yaml`
# runs the transcription x solver matrix into BUILD_DIR/benchmarks/results/bench_transcriptions/
# (bench.csv, bench.md, PNG plots). A failing benchmark does not stop the others; the exit
# status is 1 if any failed.
set -u

build_dir=${1:-build}
bench_dir="$build_dir/benchmarks"
script_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
extra_list="$script_dir/extra_benchmarks.txt"

if [ ! -d "$bench_dir" ]; then
  echo "run_all.sh: no $bench_dir; build first (make build)" >&2
  exit 1
fi

benchmarks=()
while IFS= read -r -d '' exe; do
  benchmarks+=("$exe")
done < <(find "$bench_dir" -path '*/CMakeFiles' -prune -o -type f -name '*_bench' -perm -u+x \
           -print0 | sort -z)
if [ -f "$extra_list" ]; then
  while IFS= read -r line || [ -n "$line" ]; do
    line=${line%%#*}
    line=$(echo "$line" | xargs)  # trim
    [ -z "$line" ] && continue
    exe="$bench_dir/$line"
    if [ -x "$exe" ] && [ -f "$exe" ]; then
      case " ${benchmarks[*]-} " in
        *" $exe "*) ;;  # already found
        *) benchmarks+=("$exe") ;;
      esac
    else
      echo "run_all.sh: listed benchmark $line not found or not executable in $bench_dir" >&2
    fi
  done < "$extra_list"
fi

sotp_exe="$build_dir/bin/sotp"
bench_config="$script_dir/../examples/bench_transcriptions.yaml"
if [ ${#benchmarks[@]} -eq 0 ] && [ ! -x "$sotp_exe" ]; then
  echo "run_all.sh: no benchmark executables (*_bench) under $bench_dir" >&2
  exit 1
fi

results_dir="$bench_dir/results"
mkdir -p "$results_dir"
failed=()
for exe in "${benchmarks[@]+"${benchmarks[@]}"}"; do
  name=$(basename "$exe")
  echo
  echo "=== $name ($exe)"
  start=$(date +%s)
  "$exe" | tee "$results_dir/$name.md"
  rc=${PIPESTATUS[0]}
  echo "=== $name: exit $rc, $(( $(date +%s) - start )) s"
  [ "$rc" -ne 0 ] && failed+=("$name")
done

if [ -x "$sotp_exe" ]; then
  echo
  echo "=== sotp bench $bench_config"
  start=$(date +%s)
  "$sotp_exe" bench "$bench_config" --out "$results_dir/bench_transcriptions"
  rc=$?
  echo "=== sotp bench: exit $rc, $(( $(date +%s) - start )) s"
  [ "$rc" -ne 0 ] && failed+=("sotp bench")
  benchmarks+=("$sotp_exe bench")
fi

echo
echo "run_all.sh: ran ${#benchmarks[@]} benchmark(s); results in $results_dir"
if [ ${#failed[@]} -gt 0 ]; then
  echo "run_all.sh: failed: ${failed[*]}" >&2
  exit 1
fi
