#!/usr/bin/env bash
# End-to-end sweep benchmark (writing included), issue 3 §8.
#   bench/bench_sweep.sh [THEO] [STAGE1_VALUES]
# Runs the thesis's Table 2.4 grid (studies/sweeps/table_2_4_validation.toml) at 1 and 2 threads in
# the same run, then a small and a 10x larger grid for peak memory. STAGE1_VALUES restricts the
# stage-1 propellant axis (a TOML array) to run a stated fraction of the grid; default: all 15.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
theo=${1:-build/theo}
stage1_slice "${2:-}"
study=$table_2_4

run() {  # label threads extra-args...
  local label=$1 threads=$2; shift 2
  "$theo" sweep "$study" -o "$out/$label.h5" --overwrite --yes \
    --threads "$threads" "$@" >"$out/$label.log" 2>/dev/null
  local cases rate write
  cases=$(flew_cases "$out/$label.log")
  rate=$(flew_rate "$out/$label.log")
  write=$(flew_writing "$out/$label.log")
  local rss; rss=$(grep '^peak resident memory' "$out/$label.log" | sed -E 's/[^0-9.]*([0-9.]+) MB.*/\1/')
  local bytes; bytes=$(stat -c %s "$out/$label.h5")
  awk -v l="$label" -v t="$threads" -v c="$cases" -v r="$rate" -v w="$write" -v b="$bytes" -v m="$rss" \
    'BEGIN { printf "%-20s %2d threads %7d cases %7d traj/s  writing %5.1f%%  %6.1f B/case  peak RSS %6.1f MB\n", l, t, c, r, w, b / c, m }' 
  echo "$rate" >"$out/$label.rate"
}

machine_line
echo "engine: $("$theo" --version)"
run table_2_4_t1 1 "${sets[@]}"
run table_2_4_t2 2 "${sets[@]}"
r1=$(cat "$out/table_2_4_t1.rate"); r2=$(cat "$out/table_2_4_t2.rate")
awk -v a="$r1" -v b="$r2" 'BEGIN { printf "parallel efficiency (2 threads vs 1, same run): %.1f%%\n", 100 * b / (2 * a) }' 
# Memory independent of grid size: 10x more cases, same peak RSS.
run memory_small_7128 2 --set 'sweep.axes.stage1_propellant_kg={values=[850000.0]}' \
  --set 'sweep.axes.stage2_propellant_kg={values=[500000.0,550000.0]}'
run memory_large_71280 2 --set 'sweep.axes.stage1_propellant_kg={values=[800000.0,850000.0,900000.0,950000.0,1000000.0]}' \
  --set 'sweep.axes.stage2_propellant_kg={values=[450000.0,500000.0,550000.0,600000.0]}'
