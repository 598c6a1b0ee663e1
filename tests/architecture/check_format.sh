#!/usr/bin/env bash
# Formatting: every .h/.cc file of the project's modules, benchmarks and tests (build trees
# excluded) matches the repository's .clang-format, checked with `clang-format --dry-run -Werror`
# (Debian 12's clang-format 14; other versions may format differently). Prints every file that
# differs and how to fix it; exits 1 if any.
set -u
root=${1:?usage: check_format.sh SOURCE_DIR}
cd "$root" || exit 2
clang_format=${CLANG_FORMAT:-clang-format}
command -v "$clang_format" >/dev/null || { echo "check_format.sh: no $clang_format"; exit 2; }

dirs="core sim worker hardware idl operator_queue orchestrator analytics reports capacity security terminal cli bench tests"
files=$(find $dirs \( -type d -name 'build*' -prune \) -o -type f \( -name '*.h' -o -name '*.cc' \) \
          -print 2>/dev/null | sort)
unformatted=$(echo "$files" | xargs -r "$clang_format" --dry-run -Werror 2>&1 |
                sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' |
                sort -u)
if [ -n "$unformatted" ]; then
  for f in $unformatted; do echo "not formatted: $f (run: $clang_format -i $f)"; done
  exit 1
fi
echo "$(echo "$files" | grep -c .) files formatted"
