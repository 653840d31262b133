# Sourced by scripts/bench.sh and scripts/bench-scaleout.sh: the CMU-sized synthetic library both
# measure (`mocapkf synth --seed 1`), the scratch folders around it, and a median.

# Sets `lib` (KEEP, or a fresh temporary folder) and `work` (a fresh temporary folder), and removes
# both on exit (not a kept `lib`: it is reused by the next run).
#   bench_folders KEEP WORK_PREFIX
bench_folders() {
  keep_lib=$1
  lib=${keep_lib:-$(mktemp -d /tmp/mocapkf-bench-lib.XXXXXX)}
  work=$(mktemp -d "/tmp/$2.XXXXXX")
  trap 'rm -rf "$work"; [ -n "$keep_lib" ] || rm -rf "$lib"' EXIT
}

# Writes CLIPS synthetic clips of about FRAMES_TOTAL frames in all into LIB, unless LIB already
# holds exactly that library (a stamp file says so).
#   synth_library BIN LIB CLIPS FRAMES_TOTAL
synth_library() {
  local bin=$1 dir=$2 clips=$3 frames_total=$4
  local stamp="$dir/.synth-$clips-$frames_total"
  [ -f "$stamp" ] && return 0
  rm -rf "$dir"; mkdir -p "$dir"
  echo "synthesising $clips clips (~$frames_total frames) into $dir ..." >&2
  "$bin" synth --data tests/data --out "$dir" --clips "$clips" --frames-total "$frames_total" --seed 1 > /dev/null
  touch "$stamp"
}

# The median of the numbers on stdin, one a line.
median() { sort -g | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }
