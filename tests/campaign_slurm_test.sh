#!/usr/bin/env bash
# imubench campaign on a real Slurm (issue 28 item 3): a single-node cluster started by the test itself (munged,
# slurmctld and slurmd as root, this host the only node, every file in a temporary folder), the plan's slurm.sbatch
# submitted as a job array and --collect compared byte for byte with the same campaign run here.
# Needs root and Debian's slurm-wlm and munge (the launcher installs them); without them it is skipped (exit 77).
# Usage: campaign_slurm_test.sh BUILT_IMUBENCH SOURCE_DIR
set -u
bin="$(realpath "$1")"; src="$(realpath "$2")"
export IMUBENCH_HOME="$src"
for c in munged slurmctld slurmd sbatch sinfo scontrol; do
  command -v "$c" >/dev/null || { echo "SKIP: $c not installed (Debian slurm-wlm, munge)"; exit 77; }
done
[ "$(id -u)" -eq 0 ] || { echo "SKIP: a single-node Slurm is started as root"; exit 77; }
tmp="$(mktemp -d /tmp/imubench-slurm.XXXXXX)"; chmod 755 "$tmp"
host="$(hostname -s)"
cleanup() {
  [ -n "${SLURM_CONF:-}" ] && scontrol shutdown >/dev/null 2>&1
  for p in slurmd slurmctld munged; do [ -f "$tmp/$p.pid" ] && kill "$(cat "$tmp/$p.pid")" 2>/dev/null; done
  sleep 0.5; rm -rf "$tmp"
}
trap cleanup EXIT
fails=0; passes=0
check() {  # check NAME CONDITION...
  local name="$1"; shift
  if "$@"; then passes=$((passes+1)); else echo "FAIL: $name"; fails=$((fails+1)); fi
}

# munge, on its own socket and key.
mkdir -p "$tmp/munge" && dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none && chmod 400 "$tmp/munge/munge.key"
munged --force --key-file="$tmp/munge/munge.key" --socket="$tmp/munge/munge.socket" --pid-file="$tmp/munged.pid" \
  --log-file="$tmp/munge/munged.log" --seed-file="$tmp/munge/munged.seed" || { echo "FAIL: munged did not start"; exit 1; }
# Slurm: this host the only node, ports away from the defaults, state and spool in $tmp.
mkdir -p "$tmp/state" "$tmp/spool"
cat >"$tmp/slurm.conf" <<CONF
ClusterName=imubenchtest
SlurmctldHost=$host
SlurmctldPort=26817
SlurmdPort=26818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=imubench Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"
slurmctld -i -f "$SLURM_CONF" || { echo "FAIL: slurmctld did not start"; cat "$tmp/slurmctld.log"; exit 1; }
slurmd -f "$SLURM_CONF" || { echo "FAIL: slurmd did not start"; cat "$tmp/slurmd.log"; exit 1; }
up=0
for _ in $(seq 100); do
  sinfo -h -o '%T' 2>/dev/null | grep -qE '^(idle|mixed|allocated)' && { up=1; break; }
  sleep 0.2
done
check "the single-node cluster is up ($(sinfo -h -o '%N %T' 2>&1 | head -1))" test "$up" -eq 1
[ "$up" -eq 1 ] || { tail -5 "$tmp/slurmctld.log" "$tmp/slurmd.log"; exit 1; }

cat >"$tmp/flat.yaml" <<'YAML'
name: flat
description: flat at rest
duration_s: 3
setup: table
motion:
  - { hold_s: 3 }
estimators: [accel_tilt, complementary]
outputs: { video: false }
YAML
cat >"$tmp/spec.yaml" <<YAML
scenarios: [$tmp/flat.yaml, scenarios/spin_36dps.yaml]
set: { duration_s: 3 }
param: { estimators.complementary.cutoff_hz: [0.1, 1] }
devices: 3
pass: "tilt_rms_deg < 0.5"
YAML
"$bin" campaign "$tmp/spec.yaml" --jobs 2 --out "$tmp/local" >/dev/null 2>&1
check "the campaign runs here" test -s "$tmp/local/campaign_stats.csv"
"$bin" campaign "$tmp/spec.yaml" --plan "$tmp/plan" --chunk 5 >/dev/null 2>&1
check "12 runs in chunks of 5: an array of 3 tasks" grep -q '^#SBATCH --array=0-2%64$' "$tmp/plan/slurm.sbatch"
timeout 300 sbatch --wait --quiet "$tmp/plan/slurm.sbatch" >"$tmp/sbatch.out" 2>&1
check "sbatch --wait: the array succeeded ($(tr '\n' ' ' <"$tmp/sbatch.out"))" test $? -eq 0
check "every task wrote its log" test "$(ls "$tmp/plan/slurm" | wc -l)" -eq 3
check "every run is there" test "$(ls "$tmp/plan/runs" | wc -l)" -eq 12
"$bin" campaign --collect "$tmp/plan" --out "$tmp/coll" >/dev/null 2>&1
check "--collect is complete" test $? -eq 0
for f in campaign.csv campaign_stats.csv campaign.md index.html; do
  check "Slurm's $f is the local one" cmp -s "$tmp/local/$f" "$tmp/coll/$f"
done
echo "campaign_slurm: $passes passed, $fails failed"
[ "$fails" -eq 0 ]
