#!/usr/bin/env bash
# Downloads the whole CMU Graphics Lab Motion Capture Database, the original ASF/AMC release
# (allasfamc.zip from mocap.cs.cmu.edu, 1,083,549,385 bytes), into DIR, verifies its size and
# SHA-256, and unpacks it. Re-running resumes a cut download (HTTP Range) and skips what is done.
#
#   ./scripts/fetch-cmu.sh DIR [--base-url URL] [--sha256 HEX] [--size BYTES]
#
# --base-url (or MOCAPKF_CMU_BASE_URL): where allasfamc.zip is, for a mirror or a local copy
# (default http://mocap.cs.cmu.edu). --sha256 and --size override the expected values, for a
# mirror whose archive differs. Exit codes: 0 done, 1 download or verification failed, 2 usage.
set -euo pipefail

usage() { sed -n '6,10p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }

archive=allasfamc.zip
base_url=${MOCAPKF_CMU_BASE_URL:-http://mocap.cs.cmu.edu}
# Published by CMU as "a zipfile of all asf's and amc's" (mocap.cs.cmu.edu/faqs.php).
sha256=4b0fc3a7ba3cbb2aa23948b4cefe7efa45edf864b2b5e00713659a4f2144a591
size=1083549385
dir=
while [ $# -gt 0 ]; do
  case "$1" in
    --base-url) [ $# -ge 2 ] || usage; base_url=$2; shift 2 ;;
    --sha256)   [ $# -ge 2 ] || usage; sha256=$2; shift 2 ;;
    --size)     [ $# -ge 2 ] || usage; size=$2; shift 2 ;;
    -h|--help)  usage ;;
    -*) echo "fetch-cmu.sh: unknown option $1" >&2; usage ;;
    *)  [ -z "$dir" ] || usage; dir=$1; shift ;;
  esac
done
[ -n "$dir" ] || usage
case "$size" in ''|*[!0-9]*) echo "fetch-cmu.sh: --size must be a byte count, got '$size'" >&2; exit 2 ;; esac
for tool in curl unzip sha256sum; do
  command -v "$tool" >/dev/null 2>&1 || { echo "fetch-cmu.sh: $tool is missing (./scripts/setup.sh installs it)" >&2; exit 1; }
done

mkdir -p "$dir"
zip=$dir/$archive
part=$zip.part
done_mark=$dir/.$archive.unpacked
url=${base_url%/}/$archive

if [ -f "$done_mark" ] && [ -f "$zip" ]; then
  echo "fetch-cmu.sh: $zip is already downloaded, verified and unpacked in $dir"
  exit 0
fi

if [ ! -f "$zip" ]; then
  have=0
  [ -f "$part" ] && have=$(stat -c %s "$part")
  if [ "$have" -gt "$size" ]; then
    echo "fetch-cmu.sh: $part has $have bytes, more than the expected $size: starting again" >&2
    rm -f "$part"; have=0
  fi
  if [ "$have" -lt "$size" ]; then
    [ "$have" -gt 0 ] && echo "fetch-cmu.sh: resuming $url at byte $have of $size" >&2
    [ "$have" -eq 0 ] && echo "fetch-cmu.sh: downloading $url ($size bytes) to $part" >&2
    # -C -: continue from the end of the partial file. A server that ignores Range makes curl fail
    # (exit 33) rather than append the whole file again.
    progress=(--silent --show-error)
    [ -t 2 ] && progress=(--progress-bar)
    if ! curl --fail --location "${progress[@]}" --retry 3 -C - -o "$part" "$url"; then
      echo "fetch-cmu.sh: downloading $url failed; re-run to resume from byte $(stat -c %s "$part" 2>/dev/null || echo 0)" >&2
      exit 1
    fi
  fi
  got=$(stat -c %s "$part")
  if [ "$got" -ne "$size" ]; then
    echo "fetch-cmu.sh: $part has $got bytes, expected $size; re-run to resume (or pass --size for a mirror)" >&2
    exit 1
  fi
  actual=$(sha256sum "$part" | cut -d' ' -f1)
  if [ "$actual" != "$sha256" ]; then
    rm -f "$part"
    echo "fetch-cmu.sh: $url: SHA-256 mismatch: expected $sha256, got $actual; the download was deleted" >&2
    exit 1
  fi
  mv "$part" "$zip"
fi

echo "fetch-cmu.sh: unpacking $zip" >&2
if ! unzip -q -o "$zip" -d "$dir"; then
  echo "fetch-cmu.sh: unpacking $zip failed" >&2
  exit 1
fi
touch "$done_mark"
. "$(dirname "$0")/lib/shell-quote.sh"
echo "fetch-cmu.sh: done. Index it with: mocapkf index $(shell_quote "$dir") --db cmu.sqlite"
