#!/usr/bin/env bash
# The fast tests again under sanitizers, built with clang apart from build/:
#   address (default): AddressSanitizer + UndefinedBehaviorSanitizer on the unit tests of the code
#     that takes input from outside, into build-sanitize/, then every fuzz target for a bounded
#     time (FUZZ_SECONDS each, default 10; tests/fuzz/);
#   thread: ThreadSanitizer on the tests of the fleet, the queue and the terminal (their threads,
#     locks and the terminal's io and broadcast threads), into build-tsan/.
# Part of quick start 2 (scripts/run-tests.sh runs both); alone after `scripts/setup.sh --tests`.
# `FUZZ_SECONDS=600 scripts/run-sanitized-tests.sh` fuzzes longer.
# usage: run-sanitized-tests.sh [address|thread]
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-address}
seconds=${FUZZ_SECONDS:-10}
case "$mode" in
  address)
    dir=build-sanitize
    sanitize=address,undefined
    fuzz=ON
    # Every unit-test program: the wire's checks, the queue, the fleet on its fake bus, the
    # experiment and jobs files, the ledger, the terminal and its access rules, the reports, the
    # certificates, the capacity simulation, the scene files and the physics, the planners'
    # geometry, the guidance sources and the observations they read, the real robot's link.
    tests=(core_tests idl_unit_tests operator_queue_tests orchestrator_tests terminal_tests
           security_tests analytics_tests reports_tests capacity_tests sim_tests worker_tests
           hardware_tests)
    targets=("${tests[@]}" fuzzers)
    extra=(-DGUIDEFLEET_FUZZ_SECONDS="$seconds")
    export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1
    export LSAN_OPTIONS=suppressions=$PWD/scripts/lsan-suppressions.txt:print_suppressions=0
    export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
    ;;
  thread)
    dir=build-tsan
    sanitize=thread
    fuzz=OFF
    tests=(operator_queue_tests orchestrator_tests terminal_tests)
    targets=("${tests[@]}")
    extra=()
    export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1
    ;;
  *)
    echo "usage: $0 [address|thread]" >&2
    exit 2
    ;;
esac
echo "==> configuring $dir (clang, -fsanitize=$sanitize)"
# -O1 with line tables: fast to build, and every report names its file and line.
cmake -S . -B "$dir" -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=None -DCMAKE_C_FLAGS="-O1 -gline-tables-only" \
  -DCMAKE_CXX_FLAGS="-O1 -gline-tables-only" -DGUIDEFLEET_SANITIZE="$sanitize" \
  -DGUIDEFLEET_FUZZ="$fuzz" -DGUIDEFLEET_WERROR=OFF "${extra[@]}" >/dev/null
echo "==> building ${targets[*]}"
failed=()
# A target that does not build fails the run: its binary left from an earlier build is not run.
if ! cmake --build "$dir" -j "$(nproc)" --target "${targets[@]}" -- -k 0 >"$dir/build.log" 2>&1; then
  grep -E "error|FAILED" "$dir/build.log" | head -40 || true
  echo "$sanitize: FAILED: the build"
  exit 1
fi
for t in "${tests[@]}"; do
  binary=$(find "$dir/tests" -type f -name "$t" -perm -u+x | head -1)
  if [ -z "$binary" ]; then
    echo "==> $t: not built"
    failed+=("$t")
    continue
  fi
  echo "==> $t ($sanitize)"
  if ! timeout 900 "$binary" --gtest_brief=1 >"$dir/$t.log" 2>&1; then
    tail -80 "$dir/$t.log"
    failed+=("$t")
  else
    grep -E "^\[  PASSED  \]" "$dir/$t.log" || true
  fi
done
if [ "$fuzz" = ON ]; then
  echo "==> fuzzing: $seconds s per target"
  if ! ctest --test-dir "$dir" -L fuzz --output-on-failure -j "$(nproc)"; then
    failed+=(fuzzers)
  fi
fi
if ((${#failed[@]})); then
  echo "$sanitize: FAILED: ${failed[*]}"
  exit 1
fi
echo "$sanitize: every test passed"
