#!/usr/bin/env bash
# MPI sweep benchmark (issue 9): the same slice of the Table 2.4 grid with 1 rank x 2 threads,
# 2 ranks x 1 thread and 1 rank x 1 thread, in one run, in the order A B C B A so that drift of a
# shared machine's load cancels in the means.
#   bench/bench_sweep_mpi.sh [THEO] [STAGE1_VALUES]
# STAGE1_VALUES restricts the stage-1 propellant axis (a TOML array); default: 4 of its 15 values.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
theo=${1:-build/theo}
stage1_slice "${2:-[700000.0,800000.0,900000.0,1000000.0]}"
study=$table_2_4

run() {  # label ranks threads
  local label=$1 ranks=$2 threads=$3 launcher=()
  # --bind-to none: on a shared machine a rank pinned to a busy core cannot move (1 rank does not pin).
  [ "$ranks" -gt 1 ] && launcher=(mpirun -np "$ranks" --oversubscribe --bind-to none "${mpirun_root[@]}")
  "${launcher[@]}" "$theo" sweep "$study" -o "$out/$label.h5" --overwrite --yes --threads "$threads" \
    "${sets[@]}" >"$out/$label.log" 2>/dev/null
  local rate; rate=$(flew_rate "$out/$label.log")
  local cases; cases=$(flew_cases "$out/$label.log")
  local wall; wall=$(awk -v c="$cases" -v r="$rate" 'BEGIN { printf "%.1f", c / r }')
  local writer; writer=$(grep 'writer (rank 0)' "$out/$label.log" | sed -E 's/^ *//' || true)
  printf "%-12s %d rank(s) x %d thread(s): %7d cases in %6.1f s, %6d traj/s  %s\n" \
    "$label" "$ranks" "$threads" "$cases" "$wall" "$rate" "$writer"
  echo "$rate" >>"$out/$label.rates"
}

mean() { awk '{ s += $1; n++ } END { printf "%.0f", s / n }' "$out/$1.rates"; }

machine_line
echo "engine: $("$theo" --version); mpirun: $(mpirun --version | head -1)"
run 1rank_2thr 1 2
run 2ranks_1thr 2 1
run 1rank_1thr 1 1
run 2ranks_1thr 2 1
run 1rank_2thr 1 2
a=$(mean 1rank_2thr); b=$(mean 2ranks_1thr); c=$(mean 1rank_1thr)
echo "means: 1 rank x 2 threads $a traj/s, 2 ranks x 1 thread $b traj/s, 1 rank x 1 thread $c traj/s"
awk -v a="$a" -v b="$b" -v c="$c" 'BEGIN {
  printf "MPI overhead (2 ranks x 1 thread vs 1 rank x 2 threads): %.1f%%\n", 100 * (1 - b / a)
  printf "scaling: 2 threads %.2fx, 2 ranks %.2fx of 1 rank x 1 thread\n", a / c, b / c }'
cmp_ok=yes
h5diff -q "$out/1rank_2thr.h5" "$out/2ranks_1thr.h5" /cases /cases >/dev/null || cmp_ok=no
echo "/cases of 2 ranks identical to 1 rank (h5diff): $cmp_ok"
