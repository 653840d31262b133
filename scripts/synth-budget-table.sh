#!/usr/bin/env bash
# docs/animation.md's synthetic budget table: cubic budget keys against linear budget keys (and
# against the cubic exact minimum) at 1 and 0.5 cm on the 30 clips of
# `mocapkf synth -n 30 --frames-total 12000 --seed 3`, the synthetic set of the cubic tables.
# Prints bench/cubic_eval's TSV rows and its summary lines (median, 90th percentile, max).
#   scripts/synth-budget-table.sh [--keep DIR]
# Needs the benchmark build (./scripts/build.sh --bench); MOCAPKF_BUILD=dir names another build.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${MOCAPKF_BUILD:-build}
keep=""
while [ $# -gt 0 ]; do
  case "$1" in
    --keep) keep=$2; shift ;;
    *) echo "synth-budget-table.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
for bin in "$build/mocapkf" "$build/bench/cubic_eval"; do
  [ -x "$bin" ] || { echo "synth-budget-table.sh: $bin is missing; run ./scripts/build.sh --bench" >&2; exit 2; }
done
dir=${keep:-$(mktemp -d)}
[ -n "$keep" ] || trap 'rm -rf "$dir"' EXIT
"$build/mocapkf" synth -o "$dir/lib" -n 30 --frames-total 12000 --seed 3 --threads 1 >/dev/null
find "$dir/lib" -name '*.bvh' | sort | xargs "$build/bench/cubic_eval"
