#!/usr/bin/env bash
# Issue 10: today's engine against the new one on the same grid, in the same run, writing included.
#   bench/bench_engine_compare.sh OLD_THEO NEW_THEO [STAGE1_VALUES]
# OLD_THEO: a `theo` built from the engine the issue measured (9bab449: git worktree add --detach
# ../old 9bab449 && cmake -S ../old -B ../old/build -DCMAKE_BUILD_TYPE=Release && cmake --build
# ../old/build --target theo). Both fly this tree's studies/sweeps/table_2_4_validation.toml:
#   old   at relative_tolerance 1e-8 (its default, which met the accuracy goal then),
#   new   at 1e-8 throughout (the engine alone: same tolerance) and at the study's rule (its [integrator]:
#         1e-7, and 1e-6 after booster separation; the old engine flies a copy without that key: lib.sh),
# at 1 and 2 threads; then checks the new engine's /cases bit for bit between 1 and 2 threads.
# STAGE1_VALUES restricts the stage-1 propellant axis (a TOML array) to a stated fraction of the grid.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
old=${1:?usage: bench_engine_compare.sh OLD_THEO NEW_THEO [STAGE1_VALUES]}
new=${2:?usage: bench_engine_compare.sh OLD_THEO NEW_THEO [STAGE1_VALUES]}
stage1_slice "${3:-}"
study=$table_2_4
old_study=$(old_engine_study)

run() {  # label binary threads extra-args...
  local label=$1 theo=$2 threads=$3; shift 3
  "$theo" sweep "$study" -o "$out/$label.h5" --overwrite --yes --threads "$threads" "${sets[@]}" "$@" \
    >"$out/$label.log" 2>/dev/null
  local cases rate
  cases=$(flew_cases "$out/$label.log")
  rate=$(flew_rate "$out/$label.log")
  printf "%-16s %d thread(s) %7d cases %7d traj/s\n" "$label" "$threads" "$cases" "$rate"
  echo "$rate" >"$out/$label.rate"
}
ratio() { awk -v a="$(cat "$out/$1.rate")" -v b="$(cat "$out/$2.rate")" 'BEGIN { printf "%.2f", b / a }'; }

machine_line
echo "old: $("$old" --version)"
echo "new: $("$new" --version)"
for threads in 1 2; do
  study=$old_study run "old_1e-8_t$threads" "$old" "$threads" --set integrator.relative_tolerance=1e-8
  run "new_1e-8_t$threads" "$new" "$threads" --set integrator.relative_tolerance=1e-8 \
    --set integrator.relative_tolerance_after_boosters=1e-8
  run "new_rule_t$threads" "$new" "$threads"
done
for threads in 1 2; do
  echo "$threads thread(s): new/old at 1e-8 $(ratio "old_1e-8_t$threads" "new_1e-8_t$threads")x," \
       "new at the study's rule/old $(ratio "old_1e-8_t$threads" "new_rule_t$threads")x"
done
if h5diff -q "$out/new_rule_t1.h5" "$out/new_rule_t2.h5" /cases /cases; then
  echo "new engine /cases: bitwise identical at 1 and 2 threads"
else
  echo "new engine /cases: DIFFER between 1 and 2 threads"
fi
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
