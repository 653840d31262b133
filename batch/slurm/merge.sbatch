#!/usr/bin/env bash
# The merge job: runs after every index task succeeded (--dependency=afterok on the array) and
# merges the N shard files into $MOCAPKF_OUT. Only shards that changed since the last merge are
# copied again. Exports as in index-array.sbatch, plus MOCAPKF_OUT.
#SBATCH --job-name=mocapkf-merge
#SBATCH --cpus-per-task=1
set -euo pipefail
rm -f "$MOCAPKF_DIR/merge.done"
shards=()
for ((i = 0; i < MOCAPKF_SHARDS; i++)); do shards+=("$MOCAPKF_DIR/shard-$i-of-$MOCAPKF_SHARDS.sqlite"); done
"$MOCAPKF" merge --db "$MOCAPKF_OUT" --json "${shards[@]}" >"$MOCAPKF_DIR/merge.json"
touch "$MOCAPKF_DIR/merge.done"
