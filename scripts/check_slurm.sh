#!/usr/bin/env bash
# Runs README's two example Slurm batch scripts (the sweep with resubmission, and configuration A's
# optimization) under a real single-node Slurm on this machine and compares each file with a
# one-process run, dataset for dataset, bit for bit. The sweep script's study line is pointed at a
# 19,656-case slice of the Table 2.4 grid instead of the whole grid (694,980 cases, ~2 min per run
# on 2 cores), and its first submission is cancelled with SIGTERM, then resubmitted to resume; the
# rest of both scripts is README's text. Not part of CI (it installs packages and starts
# daemons): run it by hand, as root, on a Debian 12 machine with theo built.
#   scripts/check_slurm.sh [THEO]        (default: build/theo)
# What it does: installs Debian's slurm-wlm (with munge) if missing; starts munged, slurmctld and
# slurmd in the foreground of a temporary directory with a minimal slurm.conf (one node with this
# machine's cores, private ports and sockets, no accounting); submits each script with sbatch,
# overriding only its node and CPU counts (command-line options take precedence over #SBATCH lines)
# so that it fits one node: 2 tasks of 1 CPU; waits; compares; stops the daemons and removes the
# directory. Exit 0 when both files are identical to the one-process runs.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$PWD
theo=$(realpath "${1:-build/theo}")
[ "$(id -u)" -eq 0 ] || { echo "check_slurm.sh: run as root (it starts munged, slurmctld and slurmd)" >&2; exit 2; }
command -v slurmctld >/dev/null || DEBIAN_FRONTEND=noninteractive apt-get install -y slurm-wlm >/dev/null
tmp=$(mktemp -d /tmp/theo_slurm_XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  rm -rf "$tmp"
}
trap cleanup EXIT
host=$(hostname -s)
cpus=$(nproc)
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/job"
chown munge:munge "$tmp"
munged --force --socket="$tmp/munge.sock" --pid-file="$tmp/munged.pid" --log-file="$tmp/munged.log" \
  --seed-file="$tmp/munged.seed" --foreground >"$tmp/munged.out" 2>&1 &
pids+=($!)
cat >"$tmp/slurm.conf" <<CONF
ClusterName=theocheck
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$tmp/munge.sock
CredType=cred/munge
SlurmctldPort=16817
SlurmdPort=16818
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/builtin
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
ReturnToService=2
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=check Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$tmp/slurm.conf
sleep 1
slurmctld -D -f "$SLURM_CONF" >"$tmp/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" >"$tmp/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 30); do sinfo -h -o %t 2>/dev/null | grep -qx idle && break; sleep 1; done
sinfo -h -o "%P %t %D %c" | grep -q idle || { echo "slurm did not come up:"; tail "$tmp"/*.log; exit 1; }
echo "slurm: $(sinfo -V), node $host with $cpus CPUs idle"

# The scripts as README shows them (the n-th ```sh block after the heading that introduces it).
script() {  # marker-line-regex output-file
  awk -v m="$1" '$0 ~ m { found = 1 } found && /^```sh/ { inside = 1; next } inside && /^```/ { exit } inside' \
    "$repo/README.md" >"$2"
  [ -s "$2" ] || { echo "README: no script after /$1/" >&2; exit 1; }
}
same() {  # a.h5 b.h5 label
  /usr/bin/python3 - "$1" "$2" "$3" <<'PY'
import sys, h5py
def data(p):
    d = {}
    with h5py.File(p, "r") as f:
        f.visititems(lambda n, o: d.__setitem__(n, o[()].tobytes()) if isinstance(o, h5py.Dataset) else None)
        return d, dict(f.attrs).get("mpi_ranks"), dict(f.attrs).get("mpi_hosts", "")
a, ranks, hosts = data(sys.argv[1])
b = data(sys.argv[2])[0]
bad = sorted(k for k in set(a) | set(b) if a.get(k) != b.get(k))
print(f"{sys.argv[3]}: {len(a)} datasets, mpi_ranks {ranks}; " + ("IDENTICAL to one process" if not bad else f"DIFFER: {bad[:5]}"))
print("  " + str(hosts).strip().replace("\n", "\n  "))
sys.exit(1 if bad else 0)
PY
}
submit() {  # script label [seconds: then scancel --signal=TERM]
  local id
  id=$(cd "$tmp/job" && PATH=$(dirname "$theo"):$PATH sbatch --parsable --nodes=1 --ntasks-per-node=2 --cpus-per-task=1 \
    --output="$tmp/job/$2.out" "$1")
  if [ -n "${3:-}" ]; then
    for _ in $(seq 60); do squeue -h -j "$id" -o %T | grep -q RUNNING && break; sleep 1; done
    sleep "$3"
    scancel --signal=TERM "$id"
  fi
  for _ in $(seq 600); do squeue -h -j "$id" 2>/dev/null | grep -q . || break; sleep 1; done
  echo "job $id ($2) ended: $(sed -n 's/.*JobState=\([A-Z]*\).*/\1/p' <(scontrol show job "$id" 2>/dev/null) | head -1)"
  tail -5 "$tmp/job/$2.out"
}
ln -s "$repo/studies" "$tmp/job/studies"
rc=0
# The sweep: a 19,656-case slice of the Table 2.4 grid at relative tolerance 1e-9 (the slice and
# tolerance of tests/mpi/test_sweep_mpi.py: long enough to interrupt), written as a study file.
mkdir -p "$tmp/job/slice"
sed -e "s|^base = .*|base = \"$repo/studies/validation/validation.toml\"|" \
    -e 's|^pitch_start_s = .*|pitch_start_s = { values = [8.7, 12.7] }|' \
    -e 's|^pitch_length_s = .*|pitch_length_s = { values = [4.5, 8.5, 12.5, 15.5] }|' \
    -e 's|^stage1_propellant_kg = .*|stage1_propellant_kg = { min = 700000.0, max = 1000000.0, step = 50000.0 }|' \
    -e 's|^relative_tolerance = .*|relative_tolerance = 1e-9|' \
    studies/sweeps/table_2_4_validation.toml >"$tmp/job/slice/table_2_4_slice.toml"
script "^Example Slurm batch script" "$tmp/sweep.sbatch"
sed -i "s|^study=.*|study=slice/table_2_4_slice.toml|" "$tmp/sweep.sbatch"
(cd "$tmp/job" && "$theo" sweep slice/table_2_4_slice.toml -o "$tmp/sweep_ref.h5" --threads 2 --yes >/dev/null)
# First submission cancelled with SIGTERM to its tasks after a few seconds (as a time limit's
# --signal=TERM does), then the same script resubmitted: it resumes and must give the same bits.
submit "$tmp/sweep.sbatch" sweep_cancelled 4
rows=$(/usr/bin/python3 -c "import h5py, sys; f = h5py.File(sys.argv[1], 'r'); print(f.attrs.get('cases_done', f['cases/status'].shape[0]))" \
  "$tmp/job/table_2_4.h5" 2>/dev/null || echo "?")
echo "after the cancel: $rows rows in the file"
submit "$tmp/sweep.sbatch" sweep_resubmitted
same "$tmp/job/table_2_4.h5" "$tmp/sweep_ref.h5" "sweep (README script under Slurm, 2 ranks, cancelled, resubmitted)" || rc=1
script "^Slurm \(a cluster allocation" "$tmp/optimize.sbatch"
submit "$tmp/optimize.sbatch" optimize
"$theo" optimize studies/optimize/config_a_optimize.toml -o "$tmp/optimum_ref.h5" --threads 2 >/dev/null
same "$tmp/job/optimum.h5" "$tmp/optimum_ref.h5" "optimize (README script under Slurm, 2 ranks)" || rc=1
exit $rc
