#!/usr/bin/env bash
# Formatting: every .h/.cc file of the project's modules, benchmarks and tests (build trees
# excluded) matches the repository's .clang-format, checked with `clang-format --dry-run -Werror`
# (Debian 12's clang-format 14; other versions may format differently). Prints every file that
# differs and how to fix it; exits 1 if any.
#
# tests/architecture/format_pending.txt lists the files that were not formatted when this check
# was added (one path a line, '#' comments); they are skipped until the whole-tree format pass,
# which empties the list. A listed file that is formatted already fails the check, so the list
# only shrinks.
set -u
root=${1:?usage: check_format.sh SOURCE_DIR}
cd "$root" || exit 2
clang_format=${CLANG_FORMAT:-clang-format}
command -v "$clang_format" >/dev/null || { echo "check_format.sh: no $clang_format"; exit 2; }
pending_file=tests/architecture/format_pending.txt
pending=$( [ -f "$pending_file" ] && sed -e 's/#.*//' -e 's/[[:space:]]*$//' "$pending_file" | grep -v '^$')

dirs="core sim worker hardware idl operator_queue orchestrator analytics reports terminal cli bench tests"
files=$(find $dirs \( -type d -name 'build*' -prune \) -o -type f \( -name '*.h' -o -name '*.cc' \) \
          -print 2>/dev/null | sort)
status=0
unformatted=$(echo "$files" | xargs -r "$clang_format" --dry-run -Werror 2>&1 |
                sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' |
                sort -u)
for f in $unformatted; do
  if ! echo "$pending" | grep -qxF "$f"; then
    echo "not formatted: $f (run: $clang_format -i $f)"
    status=1
  fi
done
for f in $pending; do
  if ! echo "$unformatted" | grep -qxF "$f"; then
    if [ -f "$f" ]; then
      echo "formatted now: remove $f from $pending_file"
    else
      echo "no such file: remove $f from $pending_file"
    fi
    status=1
  fi
done
if [ $status -eq 0 ]; then
  total=$(echo "$files" | grep -c .)
  skipped=$(echo "$pending" | grep -c .)
  echo "$((total - skipped)) files formatted ($skipped pending in $pending_file)"
fi
exit $status
