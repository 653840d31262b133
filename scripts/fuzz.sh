#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan+UBSan) into build-fuzz/ and runs each of them.
#   ./scripts/fuzz.sh                     every target for 1 minute
#   ./scripts/fuzz.sh --minutes 30 bvh    one target for 30 minutes
#   ./scripts/fuzz.sh --seconds 60        every target for 60 s (what the ctest label fuzz runs)
#   ./scripts/fuzz.sh --runs 10000000 --minutes 25 bvh   stop at 10 M executions or 25 minutes
#   ./scripts/fuzz.sh --no-build --seconds 60 bvh        run an existing build-fuzz/ (ctest uses it)
#   --max-len N: the largest input in bytes (default 65536; 4096 runs several times faster)
#   --timeout S: seconds of wall time one input may take before it counts as a hang (default 10;
#                a long campaign at low priority on a loaded machine needs more, e.g. 120)
# Targets: bvh asf amc analysis. Seeds come from tests/data, dictionaries from tests/fuzz/.
# The working corpus grows in build-fuzz/corpus/<target>/; a crasher is written to
# build-fuzz/crashers/ and the script fails. Copy a crasher to tests/fuzz/crashers/<target>/
# so the normal suite replays it (tests/io/fuzz_crashers_test.cpp) once it is fixed.
# Prints one line per target: executions, seconds, executions/s.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=60
runs=-1  # libFuzzer's -runs: -1 is no limit
max_len=65536
timeout=10
build=1
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --minutes) seconds=$(( $2 * 60 )); shift 2 ;;
    --seconds) seconds=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --max-len) max_len=$2; shift 2 ;;  # bytes per input; smaller inputs run faster
    --timeout) timeout=$2; shift 2 ;;
    --no-build) build=0; shift ;;
    bvh|asf|amc|analysis) targets+=("$1"); shift ;;
    -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
    *) echo "fuzz.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
[ ${#targets[@]} -eq 0 ] && targets=(bvh asf amc analysis)

if [ $build -eq 1 ]; then
  "./scripts/setup.sh" --test >/dev/null
  args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DMOCAPKF_FUZZ=ON -DMOCAPKF_TESTS=OFF)
  if command -v ccache >/dev/null 2>&1; then
    args+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
    export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(dirname "$PWD")} CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-1}
  fi
  cmake -S . -B build-fuzz "${args[@]}" >/dev/null
  cmake --build build-fuzz -j "$(nproc 2>/dev/null || echo 2)" --target "${targets[@]/#/fuzz_}" >&2
fi
bin=build-fuzz/tests/fuzz
if [ $build -eq 0 ]; then
  for t in "${targets[@]}"; do
    # 77: the ctest tests of label fuzz report "skipped" where there is no fuzz build (CI).
    [ -x "$bin/fuzz_$t" ] || { echo "fuzz.sh: $bin/fuzz_$t is not built (run ./scripts/fuzz.sh once to build it)" >&2; exit 77; }
  done
fi

seed() {  # seed() target: the fixtures of its format (the analysis target: BVHs under 64 KB)
  case "$1" in
    bvh) find tests/data -name '*.bvh' -o -name '*.BVH' ;;
    asf) find tests/data -name '*.asf' ;;
    amc) find tests/data -name '*.amc' ;;
    analysis) find tests/data -name '*.bvh' -size -64k ;;
  esac
  [ -d "tests/fuzz/crashers/$1" ] && find "tests/fuzz/crashers/$1" -type f
  return 0
}
dict() { case "$1" in analysis) echo tests/fuzz/bvh.dict ;; *) echo "tests/fuzz/$1.dict" ;; esac; }

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:allocator_may_return_null=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
mkdir -p build-fuzz/crashers
status=0
for t in "${targets[@]}"; do
  corpus=build-fuzz/corpus/$t
  mkdir -p "$corpus"
  seed "$t" | while read -r f; do cp -n "$f" "$corpus/" 2>/dev/null || true; done
  log=build-fuzz/fuzz_$t.log
  # -rss_limit_mb: a clip that needs more than the limits allow is itself a finding.
  start=$(date +%s)
  if ! "$bin/fuzz_$t" "$corpus" -dict="$(dict "$t")" -max_total_time="$seconds" -runs="$runs" -max_len="$max_len" \
        -rss_limit_mb=1024 -timeout="$timeout" -print_final_stats=1 -artifact_prefix="build-fuzz/crashers/$t-" >"$log" 2>&1; then
    status=1
    echo "fuzz $t: FAILED, see $log and build-fuzz/crashers/" >&2
  fi
  took=$(( $(date +%s) - start ))
  done_runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  echo "fuzz $t: ${done_runs:-?} executions in ${took} s ($(( ${done_runs:-0} / (took > 0 ? took : 1) ))/s), corpus $(ls "$corpus" | wc -l) inputs"
done
exit $status
