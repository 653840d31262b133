#!/usr/bin/env bash
# One task of the index array: shard $SLURM_ARRAY_TASK_ID of $MOCAPKF_SHARDS, written to its own
# file on the shared file system (never one SQLite file from several hosts). Submitted by
# scripts/slurm-index.sh, which exports:
#   MOCAPKF          the mocapkf binary (same path on every node)
#   MOCAPKF_LIBRARY  the library folder
#   MOCAPKF_SHARDS   N
#   MOCAPKF_DIR      the shard folder: shard-I-of-N.sqlite, and shard-I-of-N.done once it completed
#   MOCAPKF_INDEX_ARGS  extra 'mocapkf index' options (optional; word-split)
#SBATCH --job-name=mocapkf-index
#SBATCH --cpus-per-task=2
set -uo pipefail
i=${SLURM_ARRAY_TASK_ID:?not inside a Slurm array task}
base="$MOCAPKF_DIR/shard-$i-of-$MOCAPKF_SHARDS"
rm -f "$base.done"
# shellcheck disable=SC2086  # MOCAPKF_INDEX_ARGS is a list of options
"$MOCAPKF" index "$MOCAPKF_LIBRARY" --shard "slurm/$MOCAPKF_SHARDS" --db "$base.sqlite" --prune \
  --threads "${SLURM_CPUS_PER_TASK:-0}" --json ${MOCAPKF_INDEX_ARGS:-} >"$base.json"
rc=$?
# 3: the shard completed and some files failed; they are recorded, which is a result, not an error.
if [ "$rc" -eq 0 ] || [ "$rc" -eq 3 ]; then
  echo "$rc" >"$base.done"
  exit 0
fi
echo "mocapkf-index: shard $i of $MOCAPKF_SHARDS failed with exit code $rc" >&2
exit "$rc"
