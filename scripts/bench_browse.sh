#!/usr/bin/env bash
# Times `mocapkf browse` on the CMU-sized synthetic library (as scripts/bench.sh makes it), and
# the library page's load time in Chromium.
#   scripts/bench_browse.sh [--small] [--keep DIR] [--threads N]
set -euo pipefail
cd "$(dirname "$0")/.."
clips=2534; frames_total=4250000; keep=""; threads=2
while [ $# -gt 0 ]; do
  case "$1" in
    --small) clips=253; frames_total=425000 ;;
    --keep) keep=$2; shift ;;
    --threads) threads=$2; shift ;;
    *) echo "bench_browse.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
bin=$(./scripts/build.sh)
lib=${keep:-$(mktemp -d /tmp/mocapkf-browse-lib.XXXXXX)}
work=$(mktemp -d /tmp/mocapkf-browse-work.XXXXXX)
trap 'rm -rf "$work"; [ -n "$keep" ] || rm -rf "$lib"' EXIT
stamp="$lib/.synth-$clips-$frames_total"
[ -f "$stamp" ] || { "$bin" synth --out "$lib" --clips "$clips" --frames-total "$frames_total" --seed 1 >/dev/null; touch "$stamp"; }
"$bin" index "$lib" --db "$work/i.sqlite" --threads "$threads" >/dev/null 2>&1 || true
echo "index: $(stat -c %s "$work/i.sqlite") bytes, clip_assets $(sqlite3 "$work/i.sqlite" "SELECT SUM(length(parents)+length(pose_frames)+length(poses)+length(curve_frames)+length(curve)+length(candidates)) FROM clip_assets") bytes over $(sqlite3 "$work/i.sqlite" "SELECT COUNT(*) FROM clip_assets") clips"
echo "browse (first run): $("$bin" browse --db "$work/i.sqlite" --out "$work/site" --threads "$threads" --json)"
echo "browse (re-run):    $("$bin" browse --db "$work/i.sqlite" --out "$work/site" --threads "$threads" --json)"
echo "site: $(du -sm "$work/site" | cut -f1) MB; play/ $(du -sm "$work/site/play" | cut -f1) MB"
node tests/browser/load_time.js "file://$work/site/index.html" 3
first=$(ls "$work/site/clips" | head -1)
node tests/browser/load_time.js "file://$work/site/clips/$first" 3
