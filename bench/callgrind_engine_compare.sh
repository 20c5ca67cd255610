#!/usr/bin/env bash
# Issue 10: instructions per trajectory of today's engine and the new one (callgrind: this VM has no
# hardware counters, and instruction counts do not move with the machine's load).
#   bench/callgrind_engine_compare.sh OLD_THEO NEW_THEO
# Flies one slice of the Table 2.4 grid (stage-1 propellant 850 t, stage-2 500 t: 11 x 12 x 27 =
# 3,564 cases, every pitch start, length and rate) on one thread through `theo sweep`, collecting
# only inside each case's flight (the sweep's writing and set-up are excluded): theo::fly, or, in an
# engine whose sweeps share the vertical rise, theo::SharedRises::fly (which includes the shared
# rise and the per-vehicle set-up); old at 1e-8 (from a copy of the study without the keys it
# does not know: lib.sh old_engine_study), new at 1e-8 throughout and at the study's rule (its
# [integrator] tolerances: 1e-7, and 1e-6 after booster separation).
# Prints instructions per trajectory and the ratios.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
old=${1:?usage: callgrind_engine_compare.sh OLD_THEO NEW_THEO}
new=${2:?usage: callgrind_engine_compare.sh OLD_THEO NEW_THEO}
study=$table_2_4
old_study=$(old_engine_study)
slice=(--set 'sweep.axes.stage1_propellant_kg={values=[850000.0]}' --set 'sweep.axes.stage2_propellant_kg={values=[500000.0]}')
count() {  # label binary extra-args...
  local label=$1 theo=$2; shift 2
  local flight='theo::fly*'
  # (not grep -q: it would close nm's pipe early, and pipefail would count that as no match)
  # (the engine is in theo, or, since the file commands became a module, in libtheo_files.so beside it)
  local objects=("$theo")
  [ -f "$(dirname "$theo")/libtheo_files.so" ] && objects+=("$(dirname "$theo")/libtheo_files.so")
  if nm -C "${objects[@]}" | grep 'theo::SharedRises::fly' >/dev/null; then flight='theo::SharedRises::fly*'; fi
  valgrind --tool=callgrind --callgrind-out-file="$out/$label.cg" --toggle-collect="$flight" \
    "$theo" sweep "$study" -o "$out/$label.h5" --overwrite --yes --threads 1 "${slice[@]}" "$@" \
    >"$out/$label.log" 2>"$out/$label.err"
  local cases instr
  cases=$(flew_cases "$out/$label.log")
  instr=$(grep -E 'Collected' "$out/$label.err" | sed -E 's/.*Collected : ([0-9]+).*/\1/')
  awk -v l="$label" -v c="$cases" -v i="$instr" 'BEGIN { printf "%-10s %6d cases  %10.0f instructions / trajectory\n", l, c, i / c }'
  awk -v c="$cases" -v i="$instr" 'BEGIN { printf "%.0f", i / c }' >"$out/$label.ipt"
}
echo "old: $("$old" --version), new: $("$new" --version)"
study=$old_study count old_1e-8 "$old" --set integrator.relative_tolerance=1e-8
count new_1e-8 "$new" --set integrator.relative_tolerance=1e-8 --set integrator.relative_tolerance_after_boosters=1e-8
count new_rule "$new"
o=$(cat "$out/old_1e-8.ipt")
for l in new_1e-8 new_rule; do
  awk -v l="$l" -v o="$o" -v n="$(cat "$out/$l.ipt")" 'BEGIN { printf "%s: %.2fx fewer instructions per trajectory than old at 1e-8\n", l, o / n }'
done
