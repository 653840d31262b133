#!/usr/bin/env bash
# The main job on the bundled sample library: build, index tests/data into sample.sqlite, and
# print the per-motion-type summary. Extra arguments go to 'mocapkf index'.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=$(./scripts/build.sh)
db=${MOCAPKF_DB:-sample.sqlite}
set +e
"$bin" index tests/data --db "$db" "$@"
rc=$?
set -e
# 3 = completed with some files failed (tests/data/bad holds deliberately broken files).
[ "$rc" -eq 0 ] || [ "$rc" -eq 3 ] || exit "$rc"
"$bin" query --summary --db "$db"
