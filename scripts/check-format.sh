#!/usr/bin/env bash
# Checks that every tracked C++ source follows .clang-format (the house style); names the files
# that do not. Exit 0: all formatted; 1: some differ (run `clang-format -i` on them); 2: no
# clang-format or not a git checkout.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null 2>&1 || { echo "check-format: clang-format not found (scripts/setup.sh --test installs it)" >&2; exit 2; }
git rev-parse --git-dir >/dev/null 2>&1 || { echo "check-format: not a git checkout" >&2; exit 2; }
# One clang-format process for all files (a process per file is slow on a loaded machine); it names
# each file that differs in its "file:line:col: error: code should be clang-formatted" lines.
mapfile -t bad < <(git ls-files -z -- '*.cpp' '*.hpp' | xargs -0 -r clang-format --dry-run --Werror 2>&1 |
  sed -n 's/^\(.*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' | sort -u)
if [ ${#bad[@]} -gt 0 ]; then
  echo "check-format: ${#bad[@]} file(s) differ from .clang-format (fix with: clang-format -i FILE):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "check-format: $(git ls-files -- '*.cpp' '*.hpp' | wc -l) C++ files follow .clang-format"
