#!/usr/bin/env bash
# The first run: build, index the bundled sample library (tests/data: 16 real files, 13 of them
# clips to analyse, and 3 broken files, see tests/data/README.md) into sample.sqlite, print the per-motion-type summary and the
# next commands to try. Extra arguments go to 'mocapkf index'.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=$(./scripts/build.sh --mocapkf-only)  # the tests are scripts/test.sh's job
db=${MOCAPKF_DB:-sample.sqlite}
set +e
"$bin" index tests/data --db "$db" "$@"
rc=$?
set -e
# 3 = completed, some files failed: the sample's broken files and 1-frame fixtures are recorded as failures.
[ "$rc" -eq 0 ] || [ "$rc" -eq 3 ] || exit "$rc"
"$bin" query --summary --db "$db"

# The commands to paste, quoted as mocapkf quotes the ones it prints (MOCAPKF_DB may hold anything).
. scripts/lib/shell-quote.sh
mocapkf=$(shell_quote "$(realpath --relative-to=. "$bin")")
qdb=$(shell_quote "$db")
echo
echo "Next, try:"
echo "  $mocapkf query --failures --db $qdb                  # the broken files and what is wrong with each"
echo "  $mocapkf query --search 'jump*' --db $qdb            # clips by description (FTS5)"
echo "  $mocapkf show cmu_mb/01_01.bvh --db $qdb              # one clip: its key frames and errors per method"
echo "  $mocapkf export cmu_mb/01_01.bvh --db $qdb --method budget --gltf 01_01.glb   # its budget keys with their cubic curves, for Blender or three.js"
# Only what this binary can do: browse is listed once the subcommand exists.
if "$bin" browse --help >/dev/null 2>&1; then
  echo "  $mocapkf browse --db $qdb --out site/                # a static site of the index"
fi
echo "  ./scripts/fetch-cmu.sh ~/cmu                         # the whole CMU database (1 GB), then index it"
