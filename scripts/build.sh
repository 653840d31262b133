#!/usr/bin/env bash
# Configures and builds mocapkf into build/ (or build-asan/ with --sanitize). Prints the binary's path.
#   --mocapkf-only   install only what building and running need, and build the mocapkf target
#                    alone (scripts/run.sh: the first run); otherwise every target, tests included
set -euo pipefail
cd "$(dirname "$0")/.."
only=0
for a in "$@"; do [ "$a" = "--mocapkf-only" ] && only=1; done
if [ $only -eq 1 ]; then "./scripts/setup.sh"; else "./scripts/setup.sh" --test; fi

dir=build
# -Werror always (MOCAPKF_WERROR=OFF in the environment turns it off): one setting for build.sh,
# test.sh, run.sh and CI, so switching between them never rebuilds the tree.
args=(-DCMAKE_BUILD_TYPE=Release "-DMOCAPKF_WERROR=${MOCAPKF_WERROR:-ON}")
for a in "$@"; do
  case "$a" in
    # -O1 -g1 (line tables only: enough for ASan's stack traces) compiles the Eigen-heavy
    # sources in about half the time of -O2 -g; NDEBUG as in the release build, so both builds
    # run the same code.
    --sanitize) dir=build-asan; args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DMOCAPKF_WERROR=${MOCAPKF_WERROR:-ON}" "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" -DMOCAPKF_SANITIZE=ON) ;;
    --bench)    args+=(-DMOCAPKF_BENCHMARKS=ON) ;;
    --mocapkf-only) ;;
    *) echo "build.sh: unknown option $a" >&2; exit 2 ;;
  esac
done
jobs=$(nproc 2>/dev/null || echo 2)
# ccache, where installed, shares object files between checkouts (worktrees) of this repo.
if command -v ccache >/dev/null 2>&1; then
  args+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(dirname "$PWD")} CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-1}
fi
cmake -S . -B "$dir" "${args[@]}" >/dev/null
targets=()
[ $only -eq 1 ] && targets=(--target mocapkf)
cmake --build "$dir" -j "$jobs" "${targets[@]}" >&2
echo "$PWD/$dir/mocapkf"
