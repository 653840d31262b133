#!/usr/bin/env bash
# The whole test suite: installs what is missing (setup.sh --test: the tests' tools too),
# configures, builds every target and runs ctest.
#   ./scripts/test.sh              Release build in build/
#   ./scripts/test.sh --sanitize   AddressSanitizer + UBSan build in build-asan/
set -euo pipefail
cd "$(dirname "$0")/.."
dir=build
build_args=(--bench)  # the release build compiles the micro-benchmarks too, so they cannot rot unseen
[ "${1:-}" = "--sanitize" ] && dir=build-asan && build_args=(--sanitize)
"./scripts/build.sh" "${build_args[@]}" >/dev/null
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
ctest --test-dir "$dir" --output-on-failure --no-tests=error -j "$(nproc 2>/dev/null || echo 2)"
