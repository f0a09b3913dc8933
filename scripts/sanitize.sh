#!/usr/bin/env bash
# Builds and runs the tests under the sanitizers (docs/reliability.md):
#
#   scripts/sanitize.sh [asan|tsan|all]        (default: all)
#
#   asan  the "asan" preset (AddressSanitizer + LeakSanitizer + UndefinedBehaviorSanitizer,
#         -fno-sanitize-recover=all so any UB fails its test) in build/asan, and the WHOLE
#         ctest suite;
#   tsan  the "tsan" preset (ThreadSanitizer) in build/tsan, only the threaded parts: the
#         trainer, its worker pool and NaN recovery (tests/rl), and the GUI workers (training
#         and Active SLAM: tests/app live_session_test, train_test).
#
# Prints, per sanitizer, the tests run and failed, the sanitizer reports found in the test
# logs (unsuppressed: each one also fails its test) and the build and test minutes; exits
# non-zero on any failure or report. Suppressions, only for frames entirely inside uninstrumented
# third-party libraries, are in scripts/sanitizers/ (TSan: called_from_lib for Qt and GLib; what
# that covers and its limit are in tsan.supp and docs/reliability.md). Takes long (a full instrumented build):
# run it under `nice -n 5` on a shared machine; ASL_JOBS sets the build parallelism, ASL_TEST_JOBS
# the tests run at once (both default 2).
# Not part of scripts/test.sh (CI time budget).
set -euo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
which="${1:-all}"
jobs="${ASL_JOBS:-2}"
supp="$root/scripts/sanitizers"
export QT_QPA_PLATFORM=offscreen
export CCACHE_BASEDIR="$root"

case "$which" in
  asan | tsan | all) ;;
  *)
    echo "usage: scripts/sanitize.sh [asan|tsan|all]" >&2
    exit 2
    ;;
esac

status=0
summary=()

# Counts the sanitizer reports in a ctest log: "<total> (<kinds>)".
count_reports() {
  local log="$1"
  local asan ubsan lsan tsan
  asan=$(grep -c "ERROR: AddressSanitizer" "$log" || true)
  ubsan=$(grep -c "runtime error:" "$log" || true)
  lsan=$(grep -c "ERROR: LeakSanitizer" "$log" || true)
  tsan=$(grep -c "WARNING: ThreadSanitizer" "$log" || true)
  echo "$((asan + ubsan + lsan + tsan)) (asan $asan, ubsan $ubsan, lsan $lsan, tsan $tsan)"
}

# run <preset> <build targets (empty: all)> <ctest regex (empty: all)> [runner prefix...]
run() {
  local preset="$1" targets="$2" regex="$3"
  shift 3
  local build="$root/build/$preset"
  local t0 t1 t2
  t0=$(date +%s)
  cmake --preset "$preset" >"$root/build/$preset-configure.log" 2>&1 ||
    { cat "$root/build/$preset-configure.log"; return 1; }
  if [ -n "$targets" ]; then
    # shellcheck disable=SC2086
    cmake --build "$build" -j "$jobs" --target $targets
  else
    cmake --build "$build" -j "$jobs"
  fi
  t1=$(date +%s)
  local args=(--test-dir "$build" --output-on-failure --no-tests=error -j "${ASL_TEST_JOBS:-2}")
  if [ -n "$regex" ]; then args+=(-R "$regex"); fi
  local log="$build/sanitize-ctest.log"
  local rc=0
  "$@" ctest "${args[@]}" >"$log" 2>&1 || rc=$?
  t2=$(date +%s)
  local tests failed reports
  tests=$(grep -oE "tests passed, [0-9]+ tests failed out of [0-9]+" "$log" | grep -oE "[0-9]+$" ||
    echo "?")
  failed=$(grep -oE "[0-9]+ tests failed out of" "$log" | grep -oE "^[0-9]+" || echo "?")
  reports=$(count_reports "$build/Testing/Temporary/LastTest.log")
  summary+=("$(printf '%-5s tests %s, failed %s, reports %s, build %d min, tests %d min' \
    "$preset" "$tests" "$failed" "$reports" $(((t1 - t0 + 30) / 60)) $(((t2 - t1 + 30) / 60)))")
  tail -n 25 "$log"
  if [ "$rc" -ne 0 ] || [ "${reports%% *}" != "0" ]; then status=1; fi
}

if [ "$which" = asan ] || [ "$which" = all ]; then
  # halt_on_error is the default for ASan; -fno-sanitize-recover makes UBSan abort too
  export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1:abort_on_error=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$supp/ubsan.supp"
  export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
  run asan "" ""
  unset ASAN_OPTIONS UBSAN_OPTIONS LSAN_OPTIONS
fi

if [ "$which" = tsan ] || [ "$which" = all ]; then
  export TSAN_OPTIONS="halt_on_error=0:second_deadlock_stack=1:suppressions=$supp/tsan.supp"
  # TSan needs a low-entropy address space layout: run the tests with ASLR off
  run tsan "rl_test rl_reliability_test live_session_test train_test" \
    '^(TrainerTest|WorkerPoolTest|NanRecoveryTest)\.|^(live_session_test|train_test)$' \
    setarch "$(uname -m)" -R
  unset TSAN_OPTIONS
fi

echo
printf '%s\n' "${summary[@]}"
exit $status
