#!/usr/bin/env bash
# A real SLURM cluster on this machine, running examples/slurm/render-array.sbatch.
#
#   tests/cluster/slurm.sh [SPLINEFIG]      (default: target/release/splinefig)
#
# Starts a private munged, slurmctld and slurmd (one node with this machine's CPUs, cgroup
# plugins off so it runs in a container), then checks, on a generated tree of 300 point files:
#   1. `sbatch --array=1-4 --wait` renders every input exactly once across the four shards
#      (merge-manifests with the input tree), and the outputs equal a single-machine `batch`
#      of the same tree byte for byte;
#   2. a task killed with `scancel` mid-run leaves only whole figures and a manifest, and
#      resubmitted with --skip-up-to-date renders the rest without rendering the finished
#      files again (same inode and modification time), ending equal to a single-machine batch.
# The daemons are stopped at the end. Needs root and slurm-wlm + munge (.ci/run installs them).
# Under CI (CI set) a cluster that cannot start fails the test; elsewhere it is skipped.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BIN=$(realpath "${1:-$ROOT/target/release/splinefig}")
JOB_SCRIPT="$ROOT/examples/slurm/render-array.sbatch"

say() { echo "slurm test: $*" >&2; }
fail() { say "FAILED: $*"; exit 1; }
unavailable() {
  if [ -n "${CI:-}" ]; then fail "$*"; fi
  say "skipped: $*"
  exit 0
}

[ -x "$BIN" ] || fail "no splinefig binary at $BIN (cargo build --release)"
for tool in munged slurmctld slurmd sbatch scancel sinfo scontrol; do
  command -v "$tool" >/dev/null 2>&1 || unavailable "$tool not found (apt-get install slurm-wlm munge)"
done
[ "$(id -u)" = 0 ] || unavailable "needs root (slurmd runs the jobs as root here)"

D=$(mktemp -d /tmp/splinefig-slurm.XXXXXX)
chmod 755 "$D" # munged refuses a socket folder that others cannot enter
PIDS=()
cleanup() {
  local status=$?
  for p in "${PIDS[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${PIDS[@]}"; do wait "$p" 2>/dev/null || true; done
  if [ "$status" != 0 ]; then
    for log in "$D"/slurmctld.log "$D"/slurmd.log "$D"/work/logs/*; do
      [ -f "$log" ] && { say "--- $log"; tail -n 20 "$log" >&2; }
    done
  fi
  rm -rf "$D"
}
trap cleanup EXIT

# Inherited SLURM_* variables would point the commands at another cluster.
while read -r v; do unset "$v"; done < <(env | sed -n 's/^\(SLURM_[A-Z_]*\)=.*/\1/p')

free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'; }
HOST=$(hostname -s)
CPUS=$(nproc)
MEM_MB=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 / 2 ))
mkdir -p "$D/spool" "$D/state"
cat >"$D/slurm.conf" <<EOF
ClusterName=splinefig-test
SlurmctldHost=$HOST(127.0.0.1)
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$D/munge.sock
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
KillWait=30
MailProg=/bin/true
SlurmdSpoolDir=$D/spool
StateSaveLocation=$D/state
SlurmctldPidFile=$D/slurmctld.pid
SlurmdPidFile=$D/slurmd.pid
SlurmctldLogFile=$D/slurmctld.log
SlurmdLogFile=$D/slurmd.log
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=$CPUS RealMemory=$MEM_MB State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$D/slurm.conf"

dd if=/dev/urandom of="$D/munge.key" bs=1024 count=1 status=none
chmod 400 "$D/munge.key"
munged -F --socket="$D/munge.sock" --key-file="$D/munge.key" --log-file="$D/munged.log" \
  --pid-file="$D/munged.pid" --seed-file="$D/munged.seed" >"$D/munged.out" 2>&1 &
PIDS+=($!)
for _ in $(seq 50); do [ -S "$D/munge.sock" ] && break; sleep 0.1; done
[ -S "$D/munge.sock" ] || unavailable "munged did not start ($(tail -n 3 "$D/munged.log" 2>/dev/null))"
slurmctld -D >"$D/slurmctld.out" 2>&1 &
PIDS+=($!)
slurmd -D -N "$HOST" >"$D/slurmd.out" 2>&1 &
PIDS+=($!)
state=""
for _ in $(seq 150); do
  state=$(sinfo -h -N -o '%T' 2>/dev/null | head -n 1 || true)
  [ "$state" = idle ] && break
  sleep 0.2
done
[ "$state" = idle ] || unavailable "the SLURM node did not come up (state \"$state\"; slurmctld: $(tail -n 2 "$D/slurmctld.out" 2>/dev/null))"
say "cluster up: node $HOST, $CPUS CPUs"

W="$D/work"
mkdir -p "$W/logs"
cd "$W"
python3 "$ROOT/tests/cluster/make_tree.py" data 300
FILES=$(find data -type f | wc -l)

# 1. Four shards on the scheduler against one batch on this machine.
"$BIN" batch data --recursive --out-dir ref -q -j "$CPUS"
sbatch --wait --parsable --array=1-4 --chdir="$W" --output="$W/logs/array-%A_%a.out" \
  --export=ALL,SPLINEFIG="$BIN" "$JOB_SCRIPT" >/dev/null \
  || fail "the array job failed"
for k in 1 2 3 4; do
  [ -f "out/manifest-$k.json" ] || fail "task $k wrote no out/manifest-$k.json"
done
"$BIN" merge-manifests out/manifest-*.json --inputs data --recursive -o merged.json \
  || fail "merge-manifests refused the four shards"
python3 - "$FILES" <<'EOF' || fail "the merged manifest does not list every input once, rendered"
import json, sys
m = json.load(open("merged.json"))
files = int(sys.argv[1])
rel = [e["relative"] for e in m["entries"]]
assert len(rel) == files == len(set(rel)), (len(rel), files)
assert all(e["status"] == "rendered" for e in m["entries"])
assert m["shards"] == 4 and m["summary"]["rendered"] == files, m["summary"]
EOF
diff -r -x 'manifest-*' ref out >/dev/null || fail "the shards' figures differ from a single-machine batch"
say "4 shards rendered $FILES files once each, byte-identical to one batch"

# 2. Kill a running task, resubmit it with --skip-up-to-date. Big figures and one worker
# make it run for several seconds, long enough to be cancelled after its first figures.
BIG=(--width 2400 --height 2400)
rm -rf out
job=$(SHARDS=1 sbatch --parsable --array=1 --chdir="$W" --output="$W/logs/killed-%A_%a.out" \
  --export=ALL,SPLINEFIG="$BIN",SHARDS=1 "$JOB_SCRIPT" "${BIG[@]}")
job=${job%%;*}
journal=out/manifest-1.jsonl
for _ in $(seq 600); do
  n=$(grep -c '"status":"rendered"' "$journal" 2>/dev/null || true)
  [ "${n:-0}" -ge 10 ] && break
  sleep 0.05
done
[ "${n:-0}" -ge 10 ] || fail "the task rendered nothing in 30 s"
scancel "$job"
for _ in $(seq 600); do
  squeue -h -j "$job" 2>/dev/null | grep -q . || break
  sleep 0.1
done
squeue -h -j "$job" 2>/dev/null | grep -q . && fail "the cancelled task is still running"
python3 - "$FILES" <<'EOF' || fail "the cancelled task's manifest is not what a stopped batch writes"
import json, os, sys
files = int(sys.argv[1])
m = json.load(open("out/manifest-1.json"))  # SIGTERM: the batch stops and writes it
done = [e for e in m["entries"] if e["status"] == "rendered"]
stopped = [e for e in m["entries"] if e["status"] == "failed"]
assert 0 < len(done) < files, len(done)
assert all(e["error"] == "interrupted before rendering" for e in stopped), stopped[:1]
assert len(done) + len(stopped) == files
with open("finished.txt", "w") as f:
    for e in done:
        st = os.stat(e["output"])
        f.write(f'{e["output"]} {st.st_ino} {st.st_mtime_ns}\n')
        assert e["sha256"]
EOF
[ -z "$(find out -name '*.tmp')" ] || fail "the cancelled task left temporary files"
before=$(wc -l <finished.txt)
say "scancel stopped the task after $before of $FILES figures"
SHARDS=1 sbatch --wait --parsable --array=1 --chdir="$W" --output="$W/logs/resumed-%A_%a.out" \
  --export=ALL,SPLINEFIG="$BIN",SHARDS=1 "$JOB_SCRIPT" "${BIG[@]}" --skip-up-to-date >/dev/null \
  || fail "the resubmitted task failed"
python3 - "$FILES" "$before" <<'EOF' || fail "the resubmitted task rendered finished files again"
import json, os, sys
files, before = int(sys.argv[1]), int(sys.argv[2])
m = json.load(open("out/manifest-1.json"))
s = m["summary"]
assert (s["up_to_date"], s["rendered"], s["failed"]) == (before, files - before, 0), s
for line in open("finished.txt"):
    path, ino, mtime = line.split()
    st = os.stat(path)
    assert (st.st_ino, st.st_mtime_ns) == (int(ino), int(mtime)), path
EOF
"$BIN" batch data --recursive --out-dir ref-big -q -j "$CPUS" "${BIG[@]}"
diff -r -x 'manifest-*' ref-big out >/dev/null || fail "the resumed figures differ from a single-machine batch"
say "resubmitted with --skip-up-to-date: $before up to date, $((FILES - before)) rendered, equal to one batch"
say "passed"
