#!/usr/bin/env bash
# Times `mocapkf browse` on the CMU-sized synthetic library (as scripts/bench.sh makes it): the
# first run and a re-run with nothing changed (each --runs times, fresh site for every first run;
# wall, CPU and peak RSS),
# the site's size by folder, the index's growth, and in Chromium the library and clip page load
# times, the library page at 25,000 rows (load, filter, search, sort, scroll) and the player's fps.
#   scripts/bench_browse.sh [--small] [--keep DIR] [--threads N] [--runs N]
# --keep DIR keeps the library (and its index, DIR/.bench-index.sqlite) for the next run.
set -euo pipefail
cd "$(dirname "$0")/.."
clips=2534; frames_total=4250000; keep=""; threads=2; runs=3
while [ $# -gt 0 ]; do
  case "$1" in
    --small) clips=253; frames_total=425000 ;;
    --keep) keep=$2; shift ;;
    --threads) threads=$2; shift ;;
    --runs) runs=$2; shift ;;
    *) echo "bench_browse.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
bin=$(./scripts/build.sh --mocapkf-only)  # the binary alone: the tests are not needed here
lib=${keep:-$(mktemp -d /tmp/mocapkf-browse-lib.XXXXXX)}
work=$(mktemp -d /tmp/mocapkf-browse-work.XXXXXX)
trap 'rm -rf "$work"; [ -n "$keep" ] || rm -rf "$lib"' EXIT
stamp="$lib/.synth-$clips-$frames_total"
[ -f "$stamp" ] || { "$bin" synth --data tests/data --out "$lib" --clips "$clips" --frames-total "$frames_total" --seed 1 >/dev/null; touch "$stamp"; }
db="$lib/.bench-index.sqlite"   # not a .bvh/.amc: the walk leaves it alone
"$bin" index "$lib" --db "$db" --threads "$threads" >/dev/null 2>&1 || true
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores"
echo "index: $(stat -c %s "$db") bytes; clip_assets $(sqlite3 "$db" "SELECT SUM(length(parents)+length(pose_frames)+length(poses)+length(curve_frames)+length(curve)+length(candidates)) FROM clip_assets") bytes over $(sqlite3 "$db" "SELECT COUNT(*) FROM clip_assets") clips (poses $(sqlite3 "$db" "SELECT SUM(length(poses)) FROM clip_assets"))"
timed() {  # wall and CPU seconds and peak RSS of one browse run, then its JSON report
  /usr/bin/time -f '%e s wall, %U s user, %S s sys, %M KB peak RSS' "$bin" browse --db "$db" --out "$work/site" --threads "$threads" --json 2>"$work/time"
  echo "  $(tail -1 "$work/time")"
}
for i in $(seq "$runs"); do
  rm -rf "$work/site"
  echo "browse (first run $i): $(timed | tr '\n' ' ')"
  echo "browse (re-run $i):    $(timed | tr '\n' ' ')"
done
echo "site: $(du -sm "$work/site" | cut -f1) MB; by folder (MB): $(cd "$work/site" && for d in clips play thumbs data assets; do printf '%s %s; ' "$d" "$(du -sm "$d" | cut -f1)"; done)"
pages=$(find "$work/site/clips" -name '*.html' | wc -l); plays=$(find "$work/site/play" -name '*.js' | wc -l)
echo "playback per clip: $(( $(du -sb "$work/site/play" | cut -f1) / (plays > 0 ? plays : 1) )) bytes; clip page: $(( $(du -sb "$work/site/clips" | cut -f1) / (pages > 0 ? pages : 1) )) bytes"
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
node tests/browser/load_time.js "file://$work/site/index.html" "$runs"
first=$(cd "$work/site/clips" && set -- *.html && echo "$1")  # not `ls | head`: SIGPIPE under pipefail
node tests/browser/load_time.js "file://$work/site/clips/$first" "$runs"
node tests/browser/library_scale.js --bench "$work/site" 25000 "$runs"
node tests/browser/play_fps.js "file://$work/site/clips/$first" 3 "$runs"
