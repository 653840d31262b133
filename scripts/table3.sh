#!/usr/bin/env bash
# The paper's Table 3 on every CMU clip of a data folder: builds mocapkf, then prints
# `mocapkf compare --markdown` (every method at the amplitude method's own K, then a summary).
#
#   scripts/table3.sh [--json OUT] [DATA_DIR] [-- COMPARE_OPTIONS...]
#
# DATA_DIR (default /work/shared/data) holds cmu_bvh_mb/*.bvh (rest_tpose.bvh left out: it is a
# single rest pose, not motion), cmu_bvh_daz/*.bvh, cmu_bvh_asfnames/*.bvh and cmu_asfamc/*.amc.
# --json OUT also writes `mocapkf compare --json` (one JSON object per clip) to OUT.
# Options after `--` go to both compare runs (e.g. -- --lowess-span 0.02 --interp slerp).
# Needs only bash and the build tools (no python, awk or jq).
set -euo pipefail
cd "$(dirname "$0")/.."

json_out=""
data=/work/shared/data
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --json) json_out="${2:?--json needs a file}"; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    -*) echo "table3.sh: unknown option $1" >&2; exit 2 ;;
    *) data="$1"; shift ;;
  esac
done
[ -d "$data" ] || { echo "table3.sh: no such folder: $data" >&2; exit 2; }

files=()
shopt -s nullglob
for f in "$data"/cmu_bvh_mb/*.bvh; do
  [ "$(basename "$f")" = rest_tpose.bvh ] || files+=("$f")
done
files+=("$data"/cmu_bvh_daz/*.bvh "$data"/cmu_bvh_asfnames/*.bvh "$data"/cmu_asfamc/*.amc)
[ ${#files[@]} -gt 0 ] || { echo "table3.sh: no CMU clips under $data" >&2; exit 2; }

bin=$(./scripts/build.sh)
echo "Table 3 on ${#files[@]} CMU clips of $data, mocapkf $(git rev-parse --short HEAD 2>/dev/null || echo '?'), $(date -u +%Y-%m-%d)"
[ ${#extra[@]} -eq 0 ] || echo "compare options: ${extra[*]}"
echo
status=0
"$bin" compare --markdown "${extra[@]}" "${files[@]}" || status=$?
if [ -n "$json_out" ]; then
  "$bin" compare --json "${extra[@]}" "${files[@]}" >"$json_out" || status=$?
fi
exit "$status"
