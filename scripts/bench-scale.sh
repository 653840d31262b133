#!/usr/bin/env bash
# End-to-end run at ten times CMU (docs/performance.md, "Ten times CMU"): synthesise a CMU-sized
# library and one --scale times larger (`mocapkf synth --seed 1`, distinct files), then on each,
# in this order: `index` (default methods), `query --summary`, `browse`; change 1 % of the clips
# (each replaced by another clip of the library, so its size and contents change) and run the three
# again. Reports wall and CPU seconds and peak RSS of every step, the index and site sizes, the
# slope per clip between the two sizes, and the large site's library page in Chromium (load,
# filter, search, sort). Prints a table, writes bench/scale.json. A benchmark, not a test.
#   scripts/bench-scale.sh [--scale N] [--clips C] [--keep DIR] [--threads T] [--links] [--runs R]
# --clips C   the base library's clips (default 2534, CMU's count; frames 1,677 a clip as CMU's)
# --scale N   the large library holds N × C clips (default 10: 25,340 clips, ~32 GB of BVH)
# --keep DIR  keeps both libraries in DIR for the next run (synthesis is slow), and this run's
#             indexes, sites and timings in DIR/work
# --links     the large library is N hard-linked copies of the base library's files instead of
#             distinct ones (N times less disk; the page cache then holds every file, so reading
#             is faster than with distinct files, and the changed 1 % are unlinked copies)
# MOCAPKF_BIN=path skips the build and uses that binary.
set -euo pipefail
cd "$(dirname "$0")/.."

clips=2534
scale=10
keep=""
threads=2
links=0
runs=3
while [ $# -gt 0 ]; do
  case "$1" in
    --scale) scale=$2; shift ;;
    --clips) clips=$2; shift ;;
    --keep) keep=$2; shift ;;
    --threads) threads=$2; shift ;;
    --links) links=1 ;;
    --runs) runs=$2; shift ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    *) echo "bench-scale.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done

bin=${MOCAPKF_BIN:-$(./scripts/build.sh)}
. scripts/lib/synth-library.sh
if [ -n "$keep" ]; then
  # The libraries stay for the next run, and so do this run's indexes and sites (DIR/work), so
  # that a later build can be measured on them without indexing again.
  root=$keep work=$keep/work
  rm -rf "$work"; mkdir -p "$work"
else
  root=$(mktemp -d /tmp/mocapkf-scale-lib.XXXXXX) work=$(mktemp -d /tmp/mocapkf-scale-work.XXXXXX)
  trap 'rm -rf "$work" "$root"' EXIT
fi

frames_per_clip=1677 # CMU: 4,250,000 frames over 2,534 clips
big=$((clips * scale))
synth_library "$bin" "$root/base" "$clips" $((clips * frames_per_clip))
if [ "$links" -eq 1 ]; then
  stamp="$root/large/.links-$scale-of-$clips"
  if [ ! -f "$stamp" ]; then
    rm -rf "$root/large"; mkdir -p "$root/large"
    for i in $(seq "$scale"); do cp -al "$root/base" "$root/large/copy$i"; done
    touch "$stamp"
  fi
else
  synth_library "$bin" "$root/large" "$big" $((big * frames_per_clip))
fi

# One step, timed: wall s, user s, sys s, peak RSS KB into $work/NAME.time; stdout to NAME.out.
step() {
  local name=$1; shift
  /usr/bin/time -f '%e %U %S %M' -o "$work/$name.time" "$@" > "$work/$name.out" 2> "$work/$name.err" ||
    { echo "bench-scale.sh: step $name failed:" >&2; tail -5 "$work/$name.err" >&2; exit 1; }
}

# Replaces every 100th clip file of LIB (sorted by path) with the next file's contents, so 1 % of
# the clips change size, contents and time; hard links are broken first so only that name changes.
change_one_percent() {
  local lib=$1 files
  mapfile -t files < <(find "$lib" -name '*.bvh' | sort)
  local i changed=0
  for ((i = 0; i + 1 < ${#files[@]}; i += 100)); do
    cp "${files[i + 1]}" "${files[i]}.new" && mv "${files[i]}.new" "${files[i]}"
    changed=$((changed + 1))
  done
  echo "$changed"
}

declare -A size_clips size_bytes
for lib in base large; do
  dir="$root/$lib"
  db="$work/$lib.sqlite" site="$work/$lib-site"
  # A kept library changed by an earlier run is made whole again only by a fresh synthesis;
  # the figures do not depend on which clips were replaced.
  size_clips[$lib]=$(find "$dir" -name '*.bvh' | wc -l)
  size_bytes[$lib]=$(du -sbL --apparent-size "$dir" | cut -f1)
  echo "$lib: ${size_clips[$lib]} clips, $((${size_bytes[$lib]} / 1000000)) MB; load average $(cut -d' ' -f1-3 /proc/loadavg)" >&2
  step "$lib.index" "$bin" index "$dir" --db "$db" --threads "$threads" --json --stats
  step "$lib.summary" "$bin" query --db "$db" --summary
  step "$lib.browse" "$bin" browse --db "$db" --out "$site" --threads "$threads" --json
  du -sb "$db" | cut -f1 > "$work/$lib.index_bytes"
  du -sb "$site" | cut -f1 > "$work/$lib.site_bytes"
  change_one_percent "$dir" > "$work/$lib.changed"
  step "$lib.reindex" "$bin" index "$dir" --db "$db" --threads "$threads" --json --stats
  step "$lib.resummary" "$bin" query --db "$db" --summary
  step "$lib.rebrowse" "$bin" browse --db "$db" --out "$site" --threads "$threads" --json
done

# The large site's library page, in the system Chromium: its own rows, as many as it has.
if command -v node > /dev/null && [ -d tests/browser/node_modules ]; then
  node tests/browser/library_scale.js --bench "$work/large-site" "${size_clips[large]}" "$runs" > "$work/chromium.txt" 2>&1 ||
    echo "(the Chromium measurement failed: $(tail -1 "$work/chromium.txt"))" >> "$work/chromium.txt"
else
  echo "(no node or tests/browser/node_modules: run scripts/setup.sh for the Chromium figures)" > "$work/chromium.txt"
fi

field() { cut -d' ' -f"$2" "$work/$1.time"; }
{
  echo "mocapkf bench-scale: $(date -u +%Y-%m-%d), $(nproc) cores, --threads $threads, load average now $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "base: ${size_clips[base]} clips, $((${size_bytes[base]} / 1000000)) MB; large: ${size_clips[large]} clips, $((${size_bytes[large]} / 1000000)) MB$([ "$links" -eq 1 ] && echo " (hard links)")"
  echo
  echo "| step | base wall s | base CPU s | base RSS MB | large wall s | large CPU s | large RSS MB | large ÷ base (CPU) |"
  echo "|---|---:|---:|---:|---:|---:|---:|---:|"
  for s in index summary browse reindex resummary rebrowse; do
    awk -v s="$s" -v bw="$(field base.$s 1)" -v bu="$(field base.$s 2)" -v bs="$(field base.$s 3)" -v br="$(field base.$s 4)" \
        -v lw="$(field large.$s 1)" -v lu="$(field large.$s 2)" -v ls="$(field large.$s 3)" -v lr="$(field large.$s 4)" 'BEGIN {
      bc = bu + bs; lc = lu + ls
      printf "| %s | %.2f | %.2f | %.0f | %.2f | %.2f | %.0f | %.2f× |\n", s, bw, bc, br / 1024, lw, lc, lr / 1024, (bc > 0 ? lc / bc : 0) }'
  done
  echo
  for lib in base large; do
    awk -v lib="$lib" -v n="${size_clips[$lib]}" -v ib="$(cat "$work/$lib.index_bytes")" -v sb="$(cat "$work/$lib.site_bytes")" \
        -v ch="$(cat "$work/$lib.changed")" 'BEGIN {
      printf "%s: index %.1f MB (%.1f KB a clip), site %.1f MB (%.1f KB a clip); re-runs after %d clips changed\n", lib, ib / 1e6, ib / n / 1e3, sb / 1e6, sb / n / 1e3, ch }'
  done
  echo
  # The slope: the extra CPU per extra clip between the two sizes, against the base's own per clip.
  for s in index browse; do
    awk -v s="$s" -v nb="${size_clips[base]}" -v nl="${size_clips[large]}" \
        -v b="$(awk '{ print $2 + $3 }' "$work/base.$s.time")" -v l="$(awk '{ print $2 + $3 }' "$work/large.$s.time")" 'BEGIN {
      printf "%s: %.2f ms CPU a clip at %d clips, %.2f ms at %d; slope between them %.2f ms a clip\n", s, 1000 * b / nb, nb, 1000 * l / nl, nl, 1000 * (l - b) / (nl - nb) }'
  done
  echo
  echo "Chromium, the large site's library page (medians of $runs):"
  cat "$work/chromium.txt"
} | tee "$work/table.txt"

mkdir -p bench
{
  printf '{"date":"%s","cores":%s,"threads":%s,"links":%s' "$(date -u +%Y-%m-%dT%H:%M:%SZ)" "$(nproc)" "$threads" "$links"
  for lib in base large; do
    printf ',"%s":{"clips":%s,"bvh_bytes":%s,"index_bytes":%s,"site_bytes":%s,"changed":%s' "$lib" "${size_clips[$lib]}" \
      "${size_bytes[$lib]}" "$(cat "$work/$lib.index_bytes")" "$(cat "$work/$lib.site_bytes")" "$(cat "$work/$lib.changed")"
    for s in index summary browse reindex resummary rebrowse; do
      read -r w u y m < "$work/$lib.$s.time"
      printf ',"%s":{"wall_s":%s,"user_s":%s,"sys_s":%s,"peak_rss_kb":%s}' "$s" "$w" "$u" "$y" "$m"
    done
    printf '}'
  done
  printf '}\n'
} > bench/scale.json
echo "wrote bench/scale.json" >&2
