#!/usr/bin/env bash
# Scale-out benchmark (docs/scale-out.md) on a CMU-sized synthetic library (mocapkf synth --seed 1).
# Each figure is the median of R rounds, interleaved (every round runs every measurement once),
# because this shared machine's speed drifts over minutes:
#  - the one-machine index, and every shard's 'index --shard I/N' (fresh files) for N in --shards;
#  - one task's fixed cost: process start (an empty library) and walk + partition (an empty shard);
#  - 'merge' of the N shards on one core (taskset -c 0) into a new file, for N in --merge-shards,
#    and the re-merge after one clip of shard 0 changed and shard 0 re-ran.
# Then projects a --scale times larger library onto --nodes, from those costs and the assumptions
# in PROJECTION below. Prints tables, writes bench/scaleout.json.
#   scripts/bench-scaleout.sh [--sweep] [--small] [--keep DIR] [--threads T] [--runs R]
#       [--shards "4 8 16"] [--merge-shards "2 4 8 16 32 64"] [--scale 100] [--nodes "16 64"]
# --sweep is the run in the docs: --runs 3 --shards "4 8 16" --merge-shards "2 4 8 16 32 64".
# MOCAPKF_BIN=path skips the build and uses that binary.
set -euo pipefail
cd "$(dirname "$0")/.."

clips=2534
frames_total=4250000
keep=""
threads=1
runs=1
shard_counts="16"
merge_counts=""
scale=100
nodes="16 64"
while [ $# -gt 0 ]; do
  case "$1" in
    --sweep) runs=3; shard_counts="4 8 16"; merge_counts="2 4 8 16 32 64" ;;
    --small) clips=253; frames_total=425000 ;;
    --keep) keep=$2; shift ;;
    --threads) threads=$2; shift ;;
    --runs) runs=$2; shift ;;
    --shards) shard_counts=$2; shift ;;
    --merge-shards) merge_counts=$2; shift ;;
    --scale) scale=$2; shift ;;
    --nodes) nodes=$2; shift ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) echo "bench-scaleout.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
merge_counts=${merge_counts:-$shard_counts}

# PROJECTION assumptions (environment overrides), stated in the output: cores per node (a list:
# nodes like this one, and bigger ones), their parallel efficiency relative to this machine's
# per-core rate at --threads (1 for nodes of --threads cores, as measured); the shared file
# system's aggregate read bandwidth and metadata rate (stat per second, all clients together).
node_cores=${NODE_CORES:-2 32}
node_eff=${NODE_EFF:-0.75}
fs_gbps=${FS_GBPS:-1}
fs_stats=${FS_STATS_PER_S:-20000}

bin=${MOCAPKF_BIN:-$(./scripts/build.sh)}
. scripts/lib/synth-library.sh
bench_folders "$keep" mocapkf-scaleout
synth_library "$bin" "$lib" "$clips" "$frames_total"
mkdir -p "$work/empty"
started=$(date +%s)

now() { date +%s.%N; }
# Wall seconds of a command (its output discarded; exit 3, files failed, is not an error).
wall() { local t0 rc=0; t0=$(now); "$@" > /dev/null 2>&1 || rc=$?; [ "$rc" -eq 0 ] || [ "$rc" -eq 3 ] || { echo "failed ($rc): $*" >&2; exit 1; }; awk -v a="$(now)" -v b="$t0" 'BEGIN { print a - b }'; }
# Column C of a whitespace-separated file, as a median.
col_median() { awk -v c="$2" '{ print $c }' "$1" | median; }
# Indexes all N shards of the library into DIR (fresh files); prints each shard's wall seconds.
index_shards() {  # N DIR
  rm -f "$2"/shard-*.sqlite*
  for ((i = 0; i < $1; i++)); do
    wall "$bin" index "$lib" --shard "$i/$1" --db "$2/shard-$i.sqlite" --threads "$threads"
  done
}

files=$(find "$lib" -type f \( -name '*.bvh' -o -name '*.asf' -o -name '*.amc' \) | wc -l)
bytes=$(find "$lib" -type f \( -name '*.bvh' -o -name '*.asf' -o -name '*.amc' \) -printf '%s\n' | awk '{ s += $1 } END { printf "%.0f\n", s }')  # %.0f: print gives 3.2e+09
find "$lib" -type f -exec cat {} + > /dev/null  # warm the page cache alike for every run

# Index phase: R rounds of {one machine, empty library, empty shard, every shard of each N}.
# Shard 65535 of 65536 is empty: groups above 1/32 of a shard go first, one to each emptiest
# shard in index order, and the library has fewer than 65,535 groups.
: > "$work/one.t"; : > "$work/start.t"; : > "$work/walk.t"
for n in $shard_counts; do : > "$work/index-$n.t"; mkdir -p "$work/n$n"; done
for ((r = 1; r <= runs; r++)); do
  echo "index round $r of $runs ..." >&2
  rm -f "$work"/one.sqlite*
  one=$(wall "$bin" index "$lib" --db "$work/one.sqlite" --threads "$threads")
  rm -f "$work"/e.sqlite*
  start=$(wall "$bin" index "$work/empty" --db "$work/e.sqlite" --threads "$threads")
  rm -f "$work"/e.sqlite*
  empty=$(wall "$bin" index "$lib" --shard 65535/65536 --db "$work/e.sqlite" --threads "$threads")
  [ "$(sqlite3 -readonly "$work/e.sqlite" "SELECT count(*) FROM clips")" -eq 0 ] || { echo "shard 65535/65536 is not empty" >&2; exit 1; }
  echo "$one" >> "$work/one.t"; echo "$start" >> "$work/start.t"
  awk -v e="$empty" -v s="$start" 'BEGIN { print e - s }' >> "$work/walk.t"
  for n in $shard_counts; do
    # Per round: sum, median and max of the shard times, and the ratios to this round's
    # one-machine run (same phase of the drift): sum / one, median / (one / N), max / (one / N).
    index_shards "$n" "$work/n$n" | sort -g | awk -v one="$one" -v n="$n" '
      { t[NR] = $1; s += $1 }
      END { m = (NR % 2) ? t[(NR + 1) / 2] : (t[NR / 2] + t[NR / 2 + 1]) / 2
            print s, m, t[NR], s / one, m * n / one, t[NR] * n / one }' >> "$work/index-$n.t"
  done
done
one=$(median < "$work/one.t"); start=$(median < "$work/start.t"); walk=$(median < "$work/walk.t")
frames=$(sqlite3 -readonly "$work/one.sqlite" "SELECT sum(frames) FROM clips")
echo "one machine: $one s at $threads thread(s); task start $start s; walk + partition $walk s (medians of $runs)" >&2

# Shards of the merge-only N, indexed once (untimed).
for n in $merge_counts; do
  [ -f "$work/n$n/shard-0.sqlite" ] && continue
  echo "indexing $n shards for the merge ..." >&2
  mkdir -p "$work/n$n"; index_shards "$n" "$work/n$n" > /dev/null
done

# Merge phase: R rounds of {merge into a new file, for each N}, then R rounds of {one clip of
# shard 0 changes, shard 0 re-runs (incremental), re-merge: copies shard 0 only}.
for n in $merge_counts; do : > "$work/merge-$n.t"; : > "$work/remerge-$n.t"; done
for ((r = 1; r <= runs; r++)); do
  echo "merge round $r of $runs ..." >&2
  for n in $merge_counts; do
    rm -f "$work/n$n"/merged.sqlite*
    wall taskset -c 0 "$bin" merge --db "$work/n$n/merged.sqlite" "$work/n$n"/shard-*.sqlite >> "$work/merge-$n.t"
  done
done
for ((r = 1; r <= runs; r++)); do
  echo "re-merge round $r of $runs ..." >&2
  for n in $merge_counts; do
    first=$(sqlite3 -readonly "$work/n$n/shard-0.sqlite" "SELECT path FROM clips ORDER BY path LIMIT 1")
    touch "$lib/$first"
    wall "$bin" index "$lib" --shard "0/$n" --db "$work/n$n/shard-0.sqlite" --threads "$threads" > /dev/null
    wall taskset -c 0 "$bin" merge --db "$work/n$n/merged.sqlite" "$work/n$n"/shard-*.sqlite >> "$work/remerge-$n.t"
  done
done

echo
echo "library: $files files, $frames frames, $((bytes / 1000000)) MB; $threads thread(s) per task; medians of $runs round(s); $(date -u +%Y-%m-%d), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "one machine $one s; one task's fixed cost: start $start s + walk and partition of the whole library $walk s"
echo
echo "| N | sum of shards s | median shard s | slowest shard s | sum / one | median / (one/N) | slowest / (one/N) | bytes max/min |"
echo "|---:|---:|---:|---:|---:|---:|---:|---:|"
index_rows=()
for n in $shard_counts; do
  f="$work/index-$n.t"
  balance=$(for ((i = 0; i < n; i++)); do
    sqlite3 -readonly "$work/n$n/shard-$i.sqlite" "SELECT sum(size) FROM (SELECT size FROM clips UNION ALL SELECT size FROM failures)"
  done | sort -g | awk 'NR == 1 { lo = $1 } { hi = $1 } END { print hi / lo }')
  v=(); for c in 1 2 3 4 5 6; do v+=("$(col_median "$f" "$c")"); done
  printf '| %d | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.3f |\n' "$n" "${v[@]}" "$balance"
  index_rows+=("{\"shards\": $n, \"sum_s\": ${v[0]}, \"median_s\": ${v[1]}, \"max_s\": ${v[2]}, \"sum_over_one\": ${v[3]}, \"median_over_share\": ${v[4]}, \"max_over_share\": ${v[5]}, \"bytes_max_over_min\": $balance}")
  imbalance=$(awk -v a="${v[5]}" -v b="${v[4]}" 'BEGIN { print a / b }')  # slowest / median, at the largest N
done
echo
echo "| N | merge s (1 core) | re-merge, 1 shard changed s | shard file MB | merged MB |"
echo "|---:|---:|---:|---:|---:|"
merge_rows=()
for n in $merge_counts; do
  m=$(median < "$work/merge-$n.t"); rm_s=$(median < "$work/remerge-$n.t")
  mb=$(du -m --apparent-size "$work/n$n/shard-1.sqlite" 2>/dev/null | cut -f1 || echo 0)
  out_mb=$(du -m --apparent-size "$work/n$n/merged.sqlite" | cut -f1)
  printf '| %d | %.2f | %.2f | %s | %s |\n' "$n" "$m" "$rm_s" "$mb" "$out_mb"
  echo "$n $m" >> "$work/merge.fit"
  merge_rows+=("{\"shards\": $n, \"merge_s\": $m, \"remerge_one_s\": $rm_s, \"merge_runs_s\": [$(paste -sd, "$work/merge-$n.t")], \"shard_mb\": $mb, \"merged_mb\": $out_mb}")
done
# merge(N) = a + b N by least squares: a is the library's rows, b the per-shard cost.
read -r merge_a merge_b < <(awk '{ x += $1; y += $2; xx += $1 * $1; xy += $1 * $2; k++ }
  END { b = (k > 1) ? (k * xy - x * y) / (k * xx - x * x) : 0; print (y - b * x) / k, b }' "$work/merge.fit")

# Projection: scale S, n nodes. Index phase = start + S walk (each task walks everything) +
# metadata (n tasks stat S files each, one metadata service) + max(analysis on the slowest
# node, reading S bytes at the aggregate bandwidth); then the merge, S a + n b (b >= 0: a
# negative fitted slope is noise).
echo
echo "projection for ${scale}x this library: per-core rate of this machine at $threads thread(s), x $node_eff on bigger nodes; shared FS $fs_gbps GB/s aggregate and $fs_stats stat/s; slowest task ${imbalance:-1}x the median"
echo
echo "| cores per node | nodes | frames per node | analysis s | reading s | walk s (local) | metadata s | merge s | total min |"
echo "|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
proj_rows=()
for cores in $node_cores; do
  for n in $nodes; do
    row=$(awk -v S="$scale" -v n="$n" -v F="$frames" -v B="$bytes" -v files="$files" -v one="$one" -v T="$threads" \
      -v cores="$cores" -v eff="$node_eff" -v bw="$fs_gbps" -v stats="$fs_stats" -v start="$start" -v walk="$walk" \
      -v a="$merge_a" -v b="$merge_b" -v imb="${imbalance:-1}" 'BEGIN {
        rate = F / (one * T) * cores * (cores == T ? 1 : eff)  # frames/s per node
        an = S * F / n / rate * imb; rd = S * B / (bw * 1e9); wk = start + S * walk
        md = n * S * files / stats; mg = S * a + n * (b > 0 ? b : 0)
        tot = wk + md + (an > rd ? an : rd) + mg
        printf "%d %d %.1fM %.0f %.0f %.0f %.0f %.0f %.1f\n", cores, n, S * F / n / 1e6, an, rd, wk, md, mg, tot / 60 }')
    read -r c0 c1 c2 c3 c4 c5 c6 c7 c8 <<< "$row"
    echo "| $c0 | $c1 | $c2 | $c3 | $c4 | $c5 | $c6 | $c7 | $c8 |"
    proj_rows+=("{\"node_cores\": $c0, \"nodes\": $c1, \"analysis_s\": $c3, \"read_s\": $c4, \"walk_s\": $c5, \"metadata_s\": $c6, \"merge_s\": $c7, \"total_min\": $c8}")
  done
done
echo
echo "merge fit: $merge_a s + $merge_b s per shard; one machine at ${scale}x: $(awk -v s="$scale" -v o="$one" 'BEGIN { printf "%.0f", s * o }') s; bench took $(( $(date +%s) - started )) s"

mkdir -p bench
{
  echo "{\"date\": \"$(date -u +%Y-%m-%d)\", \"cores\": $(nproc), \"files\": $files, \"frames\": $frames, \"bytes\": $bytes, \"threads\": $threads, \"runs\": $runs,"
  echo " \"one_machine_s\": $one, \"task_start_s\": $start, \"walk_partition_s\": $walk, \"merge_fit\": {\"a_s\": $merge_a, \"per_shard_s\": $merge_b},"
  echo " \"index\": [$(IFS=,; echo "${index_rows[*]}")],"
  echo " \"merge\": [$(IFS=,; echo "${merge_rows[*]}")],"
  echo " \"projection\": {\"scale\": $scale, \"node_eff\": $node_eff, \"fs_gbps\": $fs_gbps, \"fs_stats_per_s\": $fs_stats, \"rows\": [$(IFS=,; echo "${proj_rows[*]}")]}}"
} > bench/scaleout.json
echo "wrote bench/scaleout.json" >&2
