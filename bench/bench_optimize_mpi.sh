#!/usr/bin/env bash
# theo optimize over MPI ranks (issue 9): configuration A from scratch (studies/optimize/
# config_a_optimize.toml: seed sweep of 240 cases in 4 blocks, then 4 runs) with 1 rank x 2 threads
# (no mpirun) and 2 ranks x 1 thread, in the order A B B A B A so that drift of a shared machine's
# load cancels in the medians; then the same with AUGLAG (every run spends its 3000 trajectories:
# 12,229 in all), a load closer to what a cluster job would distribute. Prints the optimizer's wall
# time (the file's wall_time_s: study loaded to runs done, MPI start-up excluded) and the process
# wall time (mpirun's start-up included), and checks each file against the first bit for bit.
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
        return d, f.attrs["wall_time_s"], f.attrs["trajectories"]
d, wall, traj = data(path)
if not os.path.exists(ref):
    shutil.copy(path, ref)
same = data(ref)[0] == d
print(f"  {label:22s} optimizer {wall:6.2f} s  process {end - start:6.2f} s  {traj} trajectories  "
      f"identical to the first run: {'yes' if same else 'NO'}")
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
for solver in slsqp auglag; do
  echo "$solver (load before: $(cut -d' ' -f1-3 /proc/loadavg))"
  sets=(--set "optimize.algorithm=$solver")
  for i in $(seq "$repeats"); do
    run "$solver 1 rank x 2 threads" 1 2 "${solver}_1x2_$i" "${sets[@]}"
    run "$solver 2 ranks x 1 thread" 2 1 "${solver}_2x1_$i" "${sets[@]}"
  done
  a="$out/$solver 1 rank x 2 threads.times"; b="$out/$solver 2 ranks x 1 thread.times"
  echo "  medians: 1 rank x 2 threads $(median "$a" 1) s optimizer / $(median "$a" 2) s process;" \
       "2 ranks x 1 thread $(median "$b" 1) s / $(median "$b" 2) s (load after: $(cut -d' ' -f1-3 /proc/loadavg))"
done
