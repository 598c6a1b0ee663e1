#!/usr/bin/env bash
# Runs one libFuzzer target for a bounded time: first every kept regression case once (crashes
# found before, fixed, and kept in tests/fuzz/regressions/NAME/), then new inputs from the seeds
# for SECONDS. Nothing is written into the source tree: the working corpus is a temporary folder;
# a crash's input is copied to $FUZZ_ARTIFACTS (default /tmp/gf-fuzz-artifacts) and printed.
# usage: run_fuzzer.sh TARGET SECONDS REGRESSIONS_DIR [SEED_DIR_OR_FILE...]
set -euo pipefail
target=$1 seconds=$2 regressions=$3
shift 3
name=$(basename "$target")
work=$(mktemp -d "/tmp/gf-fuzz-$name.XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/corpus" "$work/artifacts"
kept=()
if [ -d "$regressions" ]; then
  while IFS= read -r -d '' f; do kept+=("$f"); done < <(find "$regressions" -type f -print0)
fi
if ((${#kept[@]})); then
  echo "==> $name: ${#kept[@]} regression cases"
  "$target" -rss_limit_mb=2048 "${kept[@]}"
fi
seeds=()
for s in "$@"; do [ -e "$s" ] && seeds+=("$s"); done
echo "==> $name: fuzzing for $seconds s from ${#seeds[@]} seed folders"
if ! "$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$work/artifacts/" "$work/corpus" "${seeds[@]}"; then
  out=${FUZZ_ARTIFACTS:-/tmp/gf-fuzz-artifacts}
  mkdir -p "$out"
  cp "$work"/artifacts/* "$out"/ 2>/dev/null || true
  echo "$name found a failing input; kept in $out:"
  for f in "$work"/artifacts/*; do
    [ -e "$f" ] || continue
    echo "  $out/$(basename "$f") (base64: $(head -c 2000 "$f" | base64 -w0))"
  done
  exit 1
fi
