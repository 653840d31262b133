#!/usr/bin/env bash
# Indexes a library on a Slurm cluster: an array job with one task per shard, then a merge job
# that runs once every task succeeded. See docs/scale-out.md.
#
#   scripts/slurm-index.sh LIBRARY OUT.sqlite --shards N [options] [sbatch options...]
#
# Options (everything else goes to both sbatch calls, e.g. --partition=cpu --time=1:00:00):
#   --shards N          number of shards (1..65536); required
#   --dir DIR           shard folder on the shared file system (default: OUT without .sqlite + .shards)
#   --mocapkf BIN       the mocapkf binary, same path on every node (default: mocapkf on PATH, else build/mocapkf)
#   --index-args "..."  extra 'mocapkf index' options, e.g. "--methods amplitude,uniform,chord"
#   --all               re-run every shard, not only failed or missing ones (after the library changed:
#                       each shard run is incremental, so this is cheap)
#   --no-wait           print the job ids and return at once
#
# Prints "index: job ID (shards LIST of N)" and "merge: job ID". Waits for both, then exits 0 if
# every shard and the merge succeeded, 1 if some shard failed or is missing (run the same command
# again: only those are re-submitted), 2 for a bad command line.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
usage() { sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }

[ $# -ge 2 ] || usage
library=$1 out=$2
shift 2
n="" dir="" bin="" index_args="" all=0 wait=1
sbatch_opts=()
while [ $# -gt 0 ]; do
  case "$1" in
    --shards) n=${2:-}; shift 2 || usage ;;
    --shards=*) n=${1#*=}; shift ;;
    --dir) dir=${2:-}; shift 2 || usage ;;
    --mocapkf) bin=${2:-}; shift 2 || usage ;;
    --index-args) index_args=${2:-}; shift 2 || usage ;;
    --all) all=1; shift ;;
    --no-wait) wait=0; shift ;;
    -h|--help) usage ;;
    --array*|--dependency*) echo "slurm-index.sh: $1 is set by this script" >&2; exit 2 ;;
    *) sbatch_opts+=("$1"); shift ;;
  esac
done
if ! [[ "$n" =~ ^[0-9]+$ ]] || [ "$n" -lt 1 ] || [ "$n" -gt 65536 ]; then
  echo "slurm-index.sh: --shards N needs a whole number 1..65536, got '$n'" >&2; exit 2
fi
[ -d "$library" ] || { echo "slurm-index.sh: $library: no such folder" >&2; exit 2; }
if [ -z "$bin" ]; then
  bin=$(command -v mocapkf || true)
  [ -n "$bin" ] || bin="$here/../build/mocapkf"
fi
[ -x "$bin" ] || { echo "slurm-index.sh: $bin: no mocapkf binary there (--mocapkf BIN)" >&2; exit 2; }
for tool in sbatch squeue; do
  command -v "$tool" >/dev/null || { echo "slurm-index.sh: $tool not found: is this a Slurm submit host?" >&2; exit 2; }
done

library=$(realpath "$library")
out=$(realpath -m "$out")
bin=$(realpath "$bin")
[ -n "$dir" ] || dir="${out%.sqlite}.shards"
dir=$(realpath -m "$dir")
mkdir -p "$dir/logs"

# Shards to run: all, or those without a .done marker (failed, killed, or never run).
todo=()
for ((i = 0; i < n; i++)); do
  if [ "$all" -eq 1 ] || [ ! -f "$dir/shard-$i-of-$n.done" ]; then todo+=("$i"); fi
done
# "0-3,5,7-8": sbatch's --array syntax, short even for thousands of shards.
ranges() {
  local out="" start="" prev=""
  for x in "$@"; do
    if [ -z "$start" ]; then start=$x
    elif [ "$x" -ne $((prev + 1)) ]; then out+="${out:+,}$start${prev:+$([ "$prev" != "$start" ] && echo "-$prev")}"; start=$x
    fi
    prev=$x
  done
  [ -z "$start" ] || out+="${out:+,}$start$([ "$prev" != "$start" ] && echo "-$prev")"
  echo "$out"
}

export MOCAPKF="$bin" MOCAPKF_LIBRARY="$library" MOCAPKF_SHARDS="$n" MOCAPKF_DIR="$dir" MOCAPKF_OUT="$out" \
  MOCAPKF_INDEX_ARGS="$index_args"
rm -f "$dir/merge.done"
job_id() { local id; id=$(cat); echo "${id%%;*}"; }  # --parsable prints "id" or "id;cluster"
jobs=()
dependency=()
if [ ${#todo[@]} -gt 0 ]; then
  list=$(ranges "${todo[@]}")
  array_id=$(sbatch --parsable --array="$list" --output="$dir/logs/index-%A_%a.out" --export=ALL \
    "${sbatch_opts[@]}" "$here/../batch/slurm/index-array.sbatch" | job_id)
  echo "index: job $array_id (shards $list of $n)"
  jobs+=("$array_id")
  dependency=(--dependency="afterok:$array_id" --kill-on-invalid-dep=yes)
else
  echo "index: every shard of $n is done (--all re-runs them)"
fi
merge_id=$(sbatch --parsable "${dependency[@]}" --output="$dir/logs/merge-%j.out" --export=ALL \
  "${sbatch_opts[@]}" "$here/../batch/slurm/merge.sbatch" | job_id)
echo "merge: job $merge_id -> $out"
jobs+=("$merge_id")
[ "$wait" -eq 1 ] || exit 0

ids=$(IFS=,; echo "${jobs[*]}")
while [ -n "$(squeue -h -j "$ids" -t PENDING,RUNNING,CONFIGURING,COMPLETING,SUSPENDED,REQUEUED -o %i 2>/dev/null || true)" ]; do
  sleep "${SLURM_INDEX_POLL_S:-2}"
done

failed=()
for ((i = 0; i < n; i++)); do [ -f "$dir/shard-$i-of-$n.done" ] || failed+=("$i"); done
if [ ${#failed[@]} -gt 0 ]; then
  echo "slurm-index.sh: ${#failed[@]} of $n shards failed or did not run: $(ranges "${failed[@]}") (logs: $dir/logs);" \
    "run the same command again to re-submit only those" >&2
  exit 1
fi
if [ ! -f "$dir/merge.done" ]; then
  echo "slurm-index.sh: the merge job $merge_id failed (log: $dir/logs/merge-$merge_id.out)" >&2
  exit 1
fi
cat "$dir/merge.json"
