#!/usr/bin/env bash
# Two builds on the same sweep, alternating, in one run: the wall-time side of "a change did not
# slow the engine" (the instruction side is bench/callgrind_engine_compare.sh).
#   bench/bench_side_by_side.sh OLD_THEO NEW_THEO [ROUNDS] [THREADS]
# Flies this tree's Table 2.4 grid (694,980 cases) ROUNDS times with each binary (default 3),
# alternating old/new so that load drifts hit both alike, on THREADS threads (default 2); prints each
# run's traj/s, both medians and their ratio.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
old=${1:?usage: bench_side_by_side.sh OLD_THEO NEW_THEO [ROUNDS] [THREADS]}
new=${2:?usage: bench_side_by_side.sh OLD_THEO NEW_THEO [ROUNDS] [THREADS]}
rounds=${3:-3}
threads=${4:-2}
echo "$(machine_line)"
echo "old: $("$old" --version), new: $("$new" --version); $table_2_4, $threads threads, $rounds rounds"
for r in $(seq "$rounds"); do
  for label in old new; do
    theo=$old; [ "$label" = new ] && theo=$new
    "$theo" sweep "$table_2_4" -o "$out/$label.h5" --overwrite --yes --threads "$threads" >"$out/$label.log" 2>/dev/null
    rate=$(flew_rate "$out/$label.log")
    echo "round $r $label: $rate traj/s"
    echo "$rate" >>"$out/$label.rates"
  done
done
median() { sort -n "$1" | awk '{ a[NR] = $1 } END { print (NR % 2 ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2) }'; }
o=$(median "$out/old.rates"); n=$(median "$out/new.rates")
awk -v o="$o" -v n="$n" 'BEGIN { printf "median: old %.0f, new %.0f traj/s; new/old %.3f\n", o, n, n / o }'
