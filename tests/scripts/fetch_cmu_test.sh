#!/usr/bin/env bash
# scripts/fetch-cmu.sh against a local HTTP server (python3's http.server, with Range support
# added, on 127.0.0.1 and a free port) that serves a small allasfamc.zip made here from real
# fixtures: a fresh download, a re-run that fetches nothing, a resume after a partial download,
# and a SHA-256 mismatch. Usage: fetch_cmu_test.sh SOURCE_DIR (as ctest runs it).
set -euo pipefail
fetch=$1/scripts/fetch-cmu.sh
data=$1/tests/data
work=$(mktemp -d "${TMPDIR:-/tmp}/fetch_cmu_test.XXXXXX")
server_pid=
cleanup() {
  local rc=$?
  if [ -n "$server_pid" ]; then
    kill "$server_pid" 2>/dev/null || true
    wait "$server_pid" 2>/dev/null || true
  fi
  rm -rf "$work"
  exit "$rc"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# The archive, laid out as CMU's is (all_asfamc/subjects/NN/).
mkdir -p "$work/www"
python3 - "$data" "$work/www/allasfamc.zip" <<'PY'
import sys, zipfile
data, out = sys.argv[1], sys.argv[2]
with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
    z.write(f"{data}/cmu_asfamc/09-run.asf", "all_asfamc/subjects/09/09.asf")
    z.write(f"{data}/cmu_asfamc/09_06-run.amc", "all_asfamc/subjects/09/09_06.amc")
PY
zip=$work/www/allasfamc.zip
size=$(stat -c %s "$zip")
sha=$(sha256sum "$zip" | cut -d' ' -f1)

# SimpleHTTPRequestHandler ignores Range; this one answers "Range: bytes=N-" with 206 and logs
# every request's Range header, so the test can see what was asked for.
cat > "$work/server.py" <<'PY'
import http.server, os, sys
root, port_file, log_file = sys.argv[1], sys.argv[2], sys.argv[3]
class Handler(http.server.SimpleHTTPRequestHandler):
    def __init__(self, *a, **k):
        super().__init__(*a, directory=root, **k)
    def log_message(self, *a):
        pass
    def do_GET(self):
        rng = self.headers.get("Range")
        with open(log_file, "a") as log:
            log.write(f"GET {self.path} range={rng}\n")
        path = self.translate_path(self.path)
        if not rng or not os.path.isfile(path):
            return super().do_GET()
        start = int(rng.removeprefix("bytes=").split("-")[0])
        with open(path, "rb") as f:
            body = f.read()[start:]
        self.send_response(206)
        self.send_header("Content-Range", f"bytes {start}-{start + len(body) - 1}/{start + len(body)}")
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        self.wfile.write(body)
server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Handler)
with open(port_file + ".tmp", "w") as f:
    f.write(str(server.server_address[1]))
os.rename(port_file + ".tmp", port_file)
server.serve_forever()
PY
python3 "$work/server.py" "$work/www" "$work/port" "$work/requests.log" &
server_pid=$!
for _ in $(seq 100); do [ -f "$work/port" ] && break; sleep 0.1; done
[ -f "$work/port" ] || fail "the test server did not start"
base=http://127.0.0.1:$(cat "$work/port")
requests() { grep -c . "$work/requests.log" 2>/dev/null || echo 0; }

check_unpacked() {
  cmp "$1/all_asfamc/subjects/09/09.asf" "$data/cmu_asfamc/09-run.asf" || fail "$1: 09.asf differs"
  cmp "$1/all_asfamc/subjects/09/09_06.amc" "$data/cmu_asfamc/09_06-run.amc" || fail "$1: 09_06.amc differs"
  cmp "$1/allasfamc.zip" "$zip" || fail "$1: the kept archive differs"
  [ ! -e "$1/allasfamc.zip.part" ] || fail "$1: the partial file was left behind"
}

# 1. Fresh download: one request, no Range, everything unpacked byte for byte.
"$fetch" "$work/fresh" --base-url "$base" --sha256 "$sha" --size "$size" 2>"$work/err" || fail "fresh: exit $? ($(cat "$work/err"))"
check_unpacked "$work/fresh"
[ "$(requests)" -eq 1 ] || fail "fresh: $(requests) requests, expected 1"
grep -q "GET /allasfamc.zip range=None" "$work/requests.log" || fail "fresh: $(cat "$work/requests.log")"

# 2. Re-run: done already, nothing fetched. The base URL comes from the environment this time.
MOCAPKF_CMU_BASE_URL=$base "$fetch" "$work/fresh" --sha256 "$sha" --size "$size" >"$work/out" || fail "re-run: exit $?"
grep -q "already downloaded" "$work/out" || fail "re-run said: $(cat "$work/out")"
[ "$(requests)" -eq 1 ] || fail "re-run made a request"

# 3. Resume: the first 1000 bytes are there; only the rest is asked for.
mkdir -p "$work/resume"
head -c 1000 "$zip" > "$work/resume/allasfamc.zip.part"
"$fetch" "$work/resume" --base-url "$base" --sha256 "$sha" --size "$size" 2>"$work/err" || fail "resume: exit $? ($(cat "$work/err"))"
grep -q "resuming $base/allasfamc.zip at byte 1000 of $size" "$work/err" || fail "resume said: $(cat "$work/err")"
tail -n 1 "$work/requests.log" | grep -q "range=bytes=1000-" || fail "resume asked: $(tail -n 1 "$work/requests.log")"
check_unpacked "$work/resume"

# 4. SHA-256 mismatch: exit 1, the download deleted, nothing unpacked.
wrong=$(printf '%064d' 0)
set +e
"$fetch" "$work/bad" --base-url "$base" --sha256 "$wrong" --size "$size" 2>"$work/err"
rc=$?
set -e
[ "$rc" -eq 1 ] || fail "mismatch: exit $rc, expected 1"
grep -q "SHA-256 mismatch: expected $wrong, got $sha; the download was deleted" "$work/err" || fail "mismatch said: $(cat "$work/err")"
[ -z "$(ls -A "$work/bad")" ] || fail "mismatch left: $(ls -A "$work/bad")"

# 5. A file the server does not have, and a bad command line.
set +e
"$fetch" "$work/missing" --base-url "$base/nothing-here" --sha256 "$sha" --size "$size" 2>"$work/err"; rc=$?
[ "$rc" -eq 1 ] || fail "404: exit $rc, expected 1"
"$fetch" 2>/dev/null; rc=$?
[ "$rc" -eq 2 ] || fail "no DIR: exit $rc, expected 2"
"$fetch" "$work/x" --size lots 2>/dev/null; rc=$?
[ "$rc" -eq 2 ] || fail "--size lots: exit $rc, expected 2"
set -e
echo "fetch-cmu.sh: fresh, re-run, resume, mismatch, 404 and usage all behaved"
