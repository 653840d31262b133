#!/usr/bin/env bash
# Installs, from Debian packages only, what mocapkf needs.
#   ./scripts/setup.sh          what building and running mocapkf need (scripts/run.sh)
#   ./scripts/setup.sh --test   that, plus what the tests, benchmarks and fuzzers need (scripts/test.sh)
# Idempotent: prints nothing and touches nothing when every package is already present.
set -euo pipefail

test=0
for a in "$@"; do
  case "$a" in
    --test) test=1 ;;
    *) echo "setup.sh: unknown option $a (--test: the tests' tools too)" >&2; exit 2 ;;
  esac
done

packages=(
  cmake g++ make pkg-config
  libtbb-dev libeigen3-dev libsqlite3-dev sqlite3 libcli11-dev
  nlohmann-json3-dev
  libtinygltf-dev           # the glTF container of export --gltf
  libzstd-dev               # the index's key poses (db/assets_row.cpp)
  curl unzip  # scripts/fetch-cmu.sh
)
if [ $test -eq 1 ]; then
  packages+=(
    libgtest-dev libbenchmark-dev
    time   # /usr/bin/time -v, for peak RSS in scripts/bench.sh
    python3     # the local HTTP server of tests/scripts/fetch_cmu_test.sh
    clang libclang-rt-14-dev  # libFuzzer targets (scripts/fuzz.sh)
    clang-format              # the house style, checked by scripts/check-format.sh
    chromium nodejs           # browser tests of the browse site (headless; tests/browser)
    blender python3-numpy     # re-import test of export --gltf (headless; tests/gltf); numpy: its glTF importer
    slurm-wlm munge           # a real local Slurm for the scale-out test
  )
  # npm: Debian's package, unless the installed nodejs brings its own (NodeSource's does).
  command -v npm >/dev/null 2>&1 || packages+=(npm)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  as_root=()
  [ "$(id -u)" -eq 0 ] || as_root=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${as_root[@]}" apt-get update -qq >/dev/null
  "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

[ $test -eq 1 ] || exit 0
# The browser tests' driver (puppeteer-core, pinned by the lock file; it drives the system
# chromium above and downloads no browser). Installed again only when the lock file changes.
browser="$(dirname "$0")/../tests/browser"
if [ ! -f "$browser/node_modules/.package-lock.json" ] || [ "$browser/package-lock.json" -nt "$browser/node_modules/.package-lock.json" ]; then
  echo "setup: npm ci in tests/browser" >&2
  (cd "$browser" && PUPPETEER_SKIP_DOWNLOAD=1 npm ci --no-audit --no-fund --ignore-scripts --loglevel=error >/dev/null)
fi

# The glTF re-import tests' validator and three.js (pinned by tests/gltf/package-lock.json).
gltf_tests="$(dirname "$0")/../tests/gltf"
if [ ! -f "$gltf_tests/node_modules/.package-lock.json" ] || [ "$gltf_tests/package-lock.json" -nt "$gltf_tests/node_modules/.package-lock.json" ]; then
  echo "setup: npm ci in tests/gltf" >&2
  (cd "$gltf_tests" && npm ci --no-audit --no-fund --ignore-scripts --loglevel=error >/dev/null)
fi
