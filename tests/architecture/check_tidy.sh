#!/usr/bin/env bash
# clang-tidy (Debian 12's clang-tidy 14) with the repository's .clang-tidy over the project's own
# non-test .cc files, as BUILD_DIR/compile_commands.json compiles them (run it after a build: the
# generated headers must exist). Findings in the project's headers count too; third-party and
# generated headers do not. Prints every finding; exits 1 if any.
#
# Cost, measured on this project's shared 2-core machine over all 86 files with .clang-tidy's 18
# checks: 3.4 min wall, 397 s of CPU (so about 3.3 min on two free cores). The first choice of 28
# checks took 7.4 min wall, over the ~4 min the suite can spare, so the costly ones were dropped
# (listed in .clang-tidy). The cost is parsing (Eigen, OMPL, Beast, nlohmann) and each check's AST
# matchers over all of it; if it grows past ~4 min, drop cli/ and bench/ from `modules` first
# (a quarter of the time: wiring and benchmarks, the heaviest to parse).
# Runs TIDY_JOBS (default 2) clang-tidy processes at a time.
set -u
root=${1:?usage: check_tidy.sh SOURCE_DIR BUILD_DIR}
build=${2:?usage: check_tidy.sh SOURCE_DIR BUILD_DIR}
jobs=${TIDY_JOBS:-2}
root=$(cd "$root" && pwd -P) || exit 2
build=$(cd "$build" && pwd -P) || exit 2
[ -f "$build/compile_commands.json" ] || {
  echo "check_tidy.sh: no $build/compile_commands.json (configure with CMAKE_EXPORT_COMPILE_COMMANDS)"
  exit 2
}
modules="core|sim|worker|hardware|idl|operator_queue|orchestrator|analytics|reports|capacity|security|terminal|cli|bench"
# GCC-only warning flags (-Wno-restrict) are unknown to clang; clang's own compiler warnings are
# not this check's business (GCC's -Werror build is), so they must not become errors either.
extra=(-extra-arg=-Wno-unknown-warning-option -extra-arg=-Wno-error)

if command -v run-clang-tidy >/dev/null; then
  out=$(run-clang-tidy -quiet -p "$build" -j "$jobs" "${extra[@]}" \
          -header-filter="^${root}/(${modules})/" "^${root}/(${modules})/.*\\.cc\$" 2>&1)
  status=$?
else
  files=$(python3 -c 'import json,re,sys
pat=re.compile(sys.argv[2])
for e in json.load(open(sys.argv[1])):
    if pat.match(e["file"]): print(e["file"])' "$build/compile_commands.json" \
            "^${root}/(${modules})/.*\\.cc\$" | sort -u)
  out=$(echo "$files" | xargs -r -P "$jobs" -n 4 clang-tidy -quiet -p "$build" "${extra[@]}" \
          -header-filter="^${root}/(${modules})/" 2>&1)
  status=$?
fi
# Keep the findings and compiler errors (without run-clang-tidy's colours); drop the progress and
# command lines.
echo "$out" | sed -E 's/\x1b\[[0-9;]*m//g' | grep -vE '^(clang-tidy-?[0-9]* |[0-9]+ warnings? generated|Suppressed [0-9]+ warnings|Use -header-filter|Enabled checks:|Running clang-tidy|^$)' || true
[ $status -eq 0 ] && echo "clang-tidy: no findings"
exit $(( status == 0 ? 0 : 1 ))
