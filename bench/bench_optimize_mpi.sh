#!/usr/bin/env bash
# theo optimize over MPI ranks (issue 9): configuration A from scratch (studies/optimize/
# config_a_optimize.toml: seed sweep of 240 cases in 4 blocks, then 4 runs) with 1 rank x 2 threads
# (no mpirun) and 2 ranks x 1 thread, in the order A B B A B A so that drift of a shared machine's
# load cancels in the medians; then the same with AUGLAG (every run spends its 3000 trajectories:
# 12,229 in all), a load closer to what a cluster job would distribute; then ONE run (the study's
# seed, AUGLAG, 12,000 trajectories) at 1 rank x 1 thread, 1 rank x 2 threads and 2 ranks x 1
# thread, where the second rank only flies parts of the run's gradients (finite-difference batches
# of 6 flights split 3 + 3). Prints the optimizer's wall time (the file's wall_time_s: study loaded
# to runs done, MPI start-up excluded), the process wall time (mpirun's start-up included) and the
# number of gradient batches, and checks each file against the first of its job bit for bit.
#   bench/bench_optimize_mpi.sh [THEO] [REPEATS]
set -euo pipefail
cd "$(dirname "$0")/.."
theo=${1:-build/theo}
repeats=${2:-3}
study=studies/optimize/config_a_optimize.toml
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
root=(); [ "$(id -u)" -eq 0 ] && root=(--allow-run-as-root)

run() {  # label ranks threads file [--set ...]
  local label=$1 ranks=$2 threads=$3 file=$4 launcher=()
  shift 4
  [ "$ranks" -gt 1 ] && launcher=(mpirun -np "$ranks" --oversubscribe --bind-to none "${root[@]}")
  local start end
  start=$(date +%s.%N)
  "${launcher[@]}" "$theo" optimize "$study" -o "$out/$file.h5" --overwrite --threads "$threads" "$@" \
    >"$out/$file.log" 2>/dev/null
  end=$(date +%s.%N)
  /usr/bin/python3 - "$out/$file.h5" "$label" "$start" "$end" "$out/${file%%_*}.ref.h5" <<'PY'
import os, shutil, sys, h5py
path, label, start, end, ref = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), sys.argv[5]
def data(p):
    d = {}
    with h5py.File(p, "r") as f:
        f.visititems(lambda n, o: d.__setitem__(n, o[()].tobytes()) if isinstance(o, h5py.Dataset) else None)
        g = f["evaluations"]
        batches = len({(r, i) for r, i, k in zip(g["run"][:], g["iteration"][:], g["gradient"][:]) if k == 1})
        return d, f.attrs["wall_time_s"], f.attrs["trajectories"], batches
d, wall, traj, batches = data(path)
if not os.path.exists(ref):
    shutil.copy(path, ref)
same = data(ref)[0] == d
print(f"  {label:30s} optimizer {wall:6.2f} s  process {end - start:6.2f} s  {traj} trajectories  "
      f"{batches} gradients  identical to the first run: {'yes' if same else 'NO'}")
with open(path + ".times", "w") as t:
    t.write(f"{wall} {end - start}\n")
PY
  cat "$out/$file.h5.times" >>"$out/$label.times"
}

median() {  # file column
  sort -n -k"$2" "$1" | awk -v c="$2" '{ v[NR] = $c } END { printf "%.2f", (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(uname -r)"
echo "engine: $("$theo" --version); mpirun: $(mpirun --version | head -1)"
compare() {  # job RANKSxTHREADS... -- [theo options]: each layout once per repeat, the order rotated
  local job=$1 layouts=() i k
  shift
  while [ "$1" != "--" ]; do layouts+=("$1"); shift; done
  shift
  echo "$job (load before: $(cut -d' ' -f1-3 /proc/loadavg))"
  for i in $(seq "$repeats"); do
    for k in "${!layouts[@]}"; do
      local l=${layouts[$(((k + i) % ${#layouts[@]}))]}
      run "$job ${l%x*} rank(s) x ${l#*x} thread(s)" "${l%x*}" "${l#*x}" "${job}_${l}_$i" "$@"
    done
  done
  local medians=""
  for l in "${layouts[@]}"; do
    local t="$out/$job ${l%x*} rank(s) x ${l#*x} thread(s).times"
    medians+=" $l: $(median "$t" 1) s optimizer / $(median "$t" 2) s process;"
  done
  echo "  medians:$medians (load after: $(cut -d' ' -f1-3 /proc/loadavg))"
}

compare slsqp 1x2 2x1 -- --set optimize.algorithm=slsqp
compare auglag 1x2 2x1 -- --set optimize.algorithm=auglag
compare onerun 1x1 1x2 2x1 -- --study-seed --set optimize.algorithm=auglag --set optimize.max_evaluations=12000
