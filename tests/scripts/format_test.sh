#!/usr/bin/env bash
# The house style is enforced: every tracked C++ source follows .clang-format
# (scripts/check-format.sh), and the check itself catches a file that does not.
# Usage: format_test.sh SOURCE_DIR (as ctest runs it).
set -euo pipefail
src=$1
"$src/scripts/check-format.sh"
# The check must be able to fail: a misformatted copy of a source in a scratch repository.
work=$(mktemp -d "${TMPDIR:-/tmp}/format_test.XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/scripts"
cp "$src/scripts/check-format.sh" "$work/scripts/"
cp "$src/.clang-format" "$work/"
printf 'int  main( ) {return 0;}\n' >"$work/bad.cpp"
git -C "$work" init -q && git -C "$work" add -A
if out=$("$work/scripts/check-format.sh" 2>&1); then
  echo "format_test: a misformatted file passed the check: $out" >&2
  exit 1
fi
grep -q 'bad.cpp' <<<"$out" || { echo "format_test: the check did not name bad.cpp: $out" >&2; exit 1; }
echo "format_test: ok"
