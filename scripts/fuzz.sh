#!/usr/bin/env bash
# Builds the libFuzzer targets (the "fuzz" preset: clang, ASan + UBSan) and runs each for a
# fixed budget, starting from tests/fuzz_corpus/<target>/; prints executions and coverage per
# target. New crashing inputs are written to build/fuzz/crashes/<target>/.
#
#   scripts/fuzz.sh [seconds per target, default 60] [target ...]
#
# Targets: world urdf carmen pgm_yaml checkpoint. Not part of CI (CI replays the corpus through
# tests/fuzz/corpus_replay_test in the normal build). See fuzz/README.md.
set -euo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
budget_s="${1:-60}"
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then targets=(world urdf carmen pgm_yaml checkpoint); fi

build="$root/build/fuzz"
cmake --preset fuzz -S "$root" >/dev/null
names=()
for t in "${targets[@]}"; do names+=("${t}_fuzz"); done
cmake --build "$build" -j2 --target "${names[@]}"

# a leak is not what these targets look for; UBSan reports abort (-fno-sanitize-recover)
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=0:allocator_may_return_null=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1}"

printf '%-12s %12s %10s %10s %8s %s\n' target executions exec/s coverage features result
status=0
for t in "${targets[@]}"; do
  work="$build/fuzz-run/$t"
  crashes="$build/crashes/$t"
  rm -rf "$work"
  mkdir -p "$work/corpus" "$crashes"
  cp "$root/tests/fuzz_corpus/$t/"* "$work/corpus/"
  log="$work/fuzz.log"
  result=ok
  if ! "$build/fuzz/${t}_fuzz" -max_total_time="$budget_s" -max_len=65536 -rss_limit_mb=2048 \
      -timeout=10 -print_final_stats=1 -artifact_prefix="$crashes/" "$work/corpus" >"$log" 2>&1; then
    result="FAILED (see $log, input in $crashes/)"
    status=1
  fi
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  last=$(grep -E "^#[0-9]+" "$log" | tail -1 || true)
  cov=$(echo "$last" | grep -o 'cov: [0-9]*' | grep -o '[0-9]*' || echo 0)
  ft=$(echo "$last" | grep -o 'ft: [0-9]*' | grep -o '[0-9]*' || echo 0)
  printf '%-12s %12s %10s %10s %8s %s\n' "$t" "$execs" "$rate" "$cov" "$ft" "$result"
done
exit $status
