#!/usr/bin/env bash
# The Slurm array job on a real Slurm: starts munged, slurmctld and slurmd on localhost with a
# config written under a temp dir, indexes a synthetic library with scripts/slurm-index.sh at
# N = 4 and checks that the merged index equals the one-machine index. Then the failure path:
# one array task is killed while it runs (scancel of that index), the wrapper exits non-zero,
# and a re-submission runs only that shard and merges to the same index. Stops the daemons it
# started (by their pid files), and only those.
#
#   tests/slurm/slurm_test.sh MOCAPKF_BINARY      (root only, as in CI; exit 77 = skipped)
set -euo pipefail
bin=$(realpath "$1")
repo=$(cd "$(dirname "$0")/../.." && pwd)
skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*" >&2; exit 1; }
[ "$(id -u)" -eq 0 ] || skip "needs root (the test runs Slurm with SlurmUser=root)"
for tool in munged slurmctld slurmd sbatch squeue scancel scontrol sinfo sqlite3; do
  command -v "$tool" >/dev/null || skip "$tool is not installed (scripts/setup.sh installs slurm-wlm, munge, sqlite3)"
done

work=$(mktemp -d /tmp/mocapkf-slurm.XXXXXX)
chmod 755 "$work"
stop_daemons() {
  local f pid
  for f in "$work/slurmd.pid" "$work/slurmctld.pid" "$work/munge/munged.pid"; do
    [ -s "$f" ] || continue
    pid=$(cat "$f")
    kill "$pid" 2>/dev/null || continue
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
  done
}
on_exit() {
  local rc=$?
  stop_daemons
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 77 ]; then
    for log in "$work"/*.log "$work"/*.shards/logs/* "$work"/run*.txt; do
      [ -f "$log" ] && { echo "---- $log"; tail -n 20 "$log"; }
    done
  fi
  rm -rf "$work"
  exit "$rc"
}
trap on_exit EXIT

# Two free ports (a port is taken when something accepts a connection on it).
port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
ctld_port=$((20000 + RANDOM % 20000))
while ! port_free "$ctld_port" || ! port_free $((ctld_port + 1)); do ctld_port=$((ctld_port + 2)); done

# munge: its own key, socket and pid file under the temp dir.
mkdir -p "$work/munge" "$work/state" "$work/spool"
chmod 700 "$work/munge"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 600 "$work/munge/munge.key"
munged --force --key-file="$work/munge/munge.key" --socket="$work/munge/munge.sock" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munged.log" --seed-file="$work/munge/seed"
chmod 755 "$work/munge"   # clients need to reach the socket

# slurm.conf: one node, localhost, with this machine's real CPUs and memory (slurmd -C).
hardware=$(slurmd -C | head -n 1 | sed 's/^NodeName=[^ ]* //')
cat >"$work/slurm.conf" <<CONF
ClusterName=mocapkftest
SlurmctldHost=localhost(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$ctld_port
SlurmdPort=$((ctld_port + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/munge.sock
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
KillWait=5
NodeName=localhost NodeAddr=127.0.0.1 $hardware State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
echo "CgroupPlugin=autodetect" >"$work/cgroup.conf"   # unused: no cgroup plugin is configured
export SLURM_CONF="$work/slurm.conf"
slurmctld -i
slurmd -N localhost
for _ in $(seq 100); do
  [ "$(sinfo -h -n localhost -o %t 2>/dev/null)" = idle ] && break
  sleep 0.3
done
[ "$(sinfo -h -n localhost -o %t)" = idle ] || fail "the local Slurm node did not come up: $(sinfo -h -o '%t %E' 2>&1)"
echo "Slurm up: controller on port $ctld_port, node localhost ($hardware)"

# A synthetic library; 'optimal' (capped at 256-frame segments, enough for every clip at its K: exact optimal on these long
# synthetic clips takes minutes) makes each shard take a few seconds, so a task can be killed
# while it runs.
methods="--methods amplitude,uniform,optimal --max-segment 256"
"$bin" synth --data "$repo/tests/data" --out "$work/lib" --clips 40 --frames-total 80000 --asfamc 0.2 --seed 2 >/dev/null
"$bin" index "$work/lib" --db "$work/one.sqlite" $methods >/dev/null 2>&1 || [ $? -eq 3 ] || fail "one-machine index"

# The index's content: every column but ids, run ids and timestamps.
content() {
  sqlite3 -readonly "$1" "
    SELECT path, size, mtime_ns, format, asf_path, subject, trial, description, motion_type, frames, fps, joints, channels,
           height, length_unit, first_frame, analysed_frames, explained_variance, approximated_roles, params_key
      FROM clips ORDER BY path;
    SELECT c.path, k.method, k.params, k.k, k.ratio_pct, k.paper_error, k.paper_rmse, k.pos_mean, k.pos_max, k.pos_mean_pct,
           k.pos_max_pct, k.pos_mean_cm, k.pos_max_cm, k.frames
      FROM keyframes k JOIN clips c ON c.id = k.clip_id ORDER BY c.path, k.method;
    SELECT path, error, size, mtime_ns, params_key FROM failures ORDER BY path;"
}
expected=$(content "$work/one.sqlite")
[ "$(sqlite3 -readonly "$work/one.sqlite" 'SELECT count(*) FROM clips')" -eq 40 ] || fail "one-machine index has not 40 clips"

wrapper=("$repo/scripts/slurm-index.sh" "$work/lib" --shards 4 --mocapkf "$bin" --index-args "$methods")

# 1. The array job and the merge, N = 4.
SLURM_INDEX_POLL_S=0.5 "${wrapper[@]:0:2}" "$work/ok.sqlite" "${wrapper[@]:2}" >"$work/run1.txt" 2>&1 || fail "wrapper exited $?"
grep -q "^index: job [0-9]* (shards 0-3 of 4)" "$work/run1.txt" || fail "no array job of shards 0-3"
grep -q "^merge: job [0-9]*" "$work/run1.txt" || fail "no merge job"
[ "$(content "$work/ok.sqlite")" = "$expected" ] || fail "the merged index differs from the one-machine index"
[ "$(sqlite3 -readonly "$work/ok.sqlite" 'SELECT count(DISTINCT shard_index) FROM shard_runs')" -eq 4 ] || fail "provenance"
echo "ok: array job of 4 shards merged to the one-machine index"

# 2. One task killed while it runs: the wrapper fails; a re-submission runs only that shard.
SLURM_INDEX_POLL_S=0.5 "${wrapper[@]:0:2}" "$work/re.sqlite" "${wrapper[@]:2}" --hold >"$work/run2.txt" 2>&1 &
wrapper_pid=$!
for _ in $(seq 100); do grep -q "^merge: job" "$work/run2.txt" && break; sleep 0.1; done
array=$(sed -n 's/^index: job \([0-9]*\).*/\1/p' "$work/run2.txt")
merge=$(sed -n 's/^merge: job \([0-9]*\).*/\1/p' "$work/run2.txt")
[ -n "$array" ] && [ -n "$merge" ] || fail "the wrapper printed no job ids"
scontrol release "$array"
scontrol release "$merge"
victim=2
for _ in $(seq 600); do
  [ -n "$(squeue -h -j "${array}_$victim" -t RUNNING -o %i 2>/dev/null)" ] && break
  sleep 0.1
done
[ -n "$(squeue -h -j "${array}_$victim" -t RUNNING -o %i)" ] || fail "task $victim never ran (or finished before it could be killed)"
scancel "${array}_$victim"
echo "killed task ${array}_$victim while it ran"
rc=0
wait "$wrapper_pid" || rc=$?
[ "$rc" -eq 1 ] || fail "the wrapper exited $rc after a task was killed, not 1"
grep -q "1 of 4 shards failed or did not run: $victim " "$work/run2.txt" || fail "the wrapper did not name shard $victim"
[ ! -f "$work/re.sqlite" ] || fail "the merge ran although a task failed"
for i in 0 1 3; do [ -f "$work/re.shards/shard-$i-of-4.done" ] || fail "shard $i did not complete"; done

SLURM_INDEX_POLL_S=0.5 "${wrapper[@]:0:2}" "$work/re.sqlite" "${wrapper[@]:2}" >"$work/run3.txt" 2>&1 || fail "re-submission exited $?"
grep -q "^index: job [0-9]* (shards $victim of 4)" "$work/run3.txt" || fail "the re-submission did not run only shard $victim"
[ "$(content "$work/re.sqlite")" = "$expected" ] || fail "after the re-submission the merged index differs from the one-machine index"
echo "ok: killed task $victim re-ran alone, and the merge equals the one-machine index"
