#!/usr/bin/env bash
# Throughput benchmark on a CMU-sized synthetic library (see README "Performance").
#   scripts/bench.sh [--small] [--clips N] [--frames-total F] [--keep DIR] [--runs R] [--micro]
# Measures, on the same files in one run: the parse floor (1 and 2 threads), `mocapkf index`
# with 1 and 2 threads (default methods; the same methods all under linear rebuilds, as the
# defaults were before budget went cubic; --methods amplitude,uniform, the two cheapest), each the
# median of R runs (default 3, interleaved in rounds) with a fresh index, wall and CPU seconds;
# prints a table, writes bench/results.json.
# --micro runs the Google Benchmark micro-benchmarks instead.
set -euo pipefail
cd "$(dirname "$0")/.."

clips=2534
frames_total=4250000
keep=""
runs=3
micro=0
while [ $# -gt 0 ]; do
  case "$1" in
    --small) clips=253; frames_total=425000 ;;
    --clips) clips=$2; frames_total=$(( $2 * 1677 )); shift ;;
    --frames-total) frames_total=$2; shift ;;
    --keep) keep=$2; shift ;;
    --runs) runs=$2; shift ;;
    --micro) micro=1 ;;
    -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
    *) echo "bench.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done

bin=$(./scripts/build.sh --bench)
build=$(dirname "$bin")

if [ "$micro" -eq 1 ]; then
  for b in "$build"/bench/*_bench; do
    echo "== $(basename "$b")"
    "$b" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true --benchmark_min_time=0.2
  done
  exit 0
fi

. scripts/lib/synth-library.sh
bench_folders "$keep" mocapkf-bench-work
synth_library "$bin" "$lib" "$clips" "$frames_total"
bytes=$(du -sb --apparent-size "$lib" | cut -f1)
nfiles=$(find "$lib" -name '*.bvh' | wc -l)

# Warm the page cache once so every measured run reads from memory alike.
"$build/bench/parse_floor" "$lib" 2 > /dev/null

# The measurements, by name: one command array each.
cmd_floor1=("$build/bench/parse_floor" "$lib" 1)
cmd_floor2=("$build/bench/parse_floor" "$lib" 2)
cmd_index1=("$bin" index "$lib" --db "$work/idx.sqlite" --threads 1 --json --stats)
cmd_index2=("$bin" index "$lib" --db "$work/idx.sqlite" --threads 2 --json --stats)
cmd_linear1=("${cmd_index1[@]}" --methods amplitude,uniform,nearopt,budget --interp linear)
cmd_linear2=("${cmd_index2[@]}" --methods amplitude,uniform,nearopt,budget --interp linear)
cmd_amp1=("${cmd_index1[@]}" --methods amplitude,uniform)
cmd_amp2=("${cmd_index2[@]}" --methods amplitude,uniform)
names=(floor1 floor2 index1 index2 linear1 linear2 amp1 amp2)

# R rounds, each running every measurement once (fresh index each time): a shared machine's speed drifts
# over minutes, and interleaving puts every measurement into every phase of the drift, so the
# ratios (× floor, 1→2 threads) compare like with like. Median wall and CPU (user + system)
# seconds; max peak RSS (KB). On a shared machine CPU time is the figure to compare.
declare -A wall cpu rss
for n in "${names[@]}"; do : > "$work/$n.times"; done
for r in $(seq "$runs"); do
  echo "round $r of $runs ..." >&2
  for n in "${names[@]}"; do
    rm -f "$work"/idx.sqlite*
    declare -n cmd="cmd_$n"
    /usr/bin/time -f "%e %M %U %S" -o "$work/time.txt" "${cmd[@]}" > "$work/$n.out"
    unset -n cmd
    cat "$work/time.txt" >> "$work/$n.times"
  done
done
for n in "${names[@]}"; do
  wall[$n]=$(cut -d' ' -f1 "$work/$n.times" | median)
  rss[$n]=$(cut -d' ' -f2 "$work/$n.times" | sort -n | tail -1)
  cpu[$n]=$(awk '{ print $3 + $4 }' "$work/$n.times" | median)
done
total_frames=$(grep -o '"frames":[0-9]*' "$work/index2.out" | head -1 | cut -d: -f2)
busy=$(grep -o '"writer_busy_s":[0-9.e+-]*' "$work/index2.out" | head -1 | cut -d: -f2)

row() {  # name label
  local n=$1 w=${wall[$1]}
  awk -v label="$2" -v w="$w" -v c="${cpu[$1]}" -v files="$nfiles" -v fr="$total_frames" -v by="$bytes" \
      -v rss="${rss[$1]}" -v f1="${wall[floor1]}" -v f2="${wall[floor2]}" -v t="${n: -1}" 'BEGIN {
    floor = (t == "1") ? f1 : f2;
    printf "| %-38s | %8.2f | %8.2f | %8.1f | %10.0f | %7.1f | %7.1f | %6.2f |\n", label, w, c, files/w, fr/w, by/w/1e6, rss/1024, w/floor }'
}

{
  echo "library: $nfiles clips, $total_frames frames, $(( bytes / 1000000 )) MB of BVH; median of $runs runs; $(date -u +%Y-%m-%d), $(nproc) cores"
  echo
  echo "| run                                    | wall s   | CPU s    | clips/s  | frames/s   | MB/s    | RSS MB  | × floor |"
  echo "|----------------------------------------|----------|----------|----------|------------|---------|---------|---------|"
  row floor1 "parse floor, 1 thread"
  row floor2 "parse floor, 2 threads"
  row index1 "index, default methods, 1 thread"
  row index2 "index, default methods, 2 threads"
  row linear1 "index, the same all linear, 1 thread"
  row linear2 "index, the same all linear, 2 threads"
  row amp1 "index, amplitude + uniform, 1 thread"
  row amp2 "index, amplitude + uniform, 2 threads"
  awk -v a="${wall[index1]}" -v b="${wall[index2]}" -v c="${wall[amp1]}" -v d="${wall[amp2]}" -v busy="$busy" -v w2="${wall[index2]}" 'BEGIN {
    printf "\n1→2-thread speed-up: default methods %.2f×, amplitude + uniform %.2f×; SQLite writer busy %.1f%% of the 2-thread run\n", a/b, c/d, 100*busy/w2 }'
  awk -v d1="${cpu[index1]}" -v d2="${cpu[index2]}" -v l1="${cpu[linear1]}" -v l2="${cpu[linear2]}" \
      -v a1="${cpu[amp1]}" -v a2="${cpu[amp2]}" 'BEGIN {
    printf "CPU time of the default methods: %.2f× / %.2f× the all-linear run, %.2f× / %.2f× amplitude + uniform (1 / 2 threads)\n", d1/l1, d2/l2, d1/a1, d2/a2 }'
} | tee "$work/table.txt"

mkdir -p bench
{
  printf '{"date":"%s","cores":%s,"clips":%s,"frames":%s,"bytes":%s,"runs":%s,"runs_median_s":{' \
    "$(date -u +%Y-%m-%dT%H:%M:%SZ)" "$(nproc)" "$nfiles" "$total_frames" "$bytes" "$runs"
  first=1
  for n in "${names[@]}"; do
    [ $first -eq 1 ] || printf ','
    first=0
    printf '"%s":{"wall_s":%s,"cpu_s":%s,"peak_rss_kb":%s}' "$n" "${wall[$n]}" "${cpu[$n]}" "${rss[$n]}"
  done
  printf '},"writer_busy_s":%s}\n' "${busy:-null}"
} > bench/results.json
echo "wrote bench/results.json" >&2
