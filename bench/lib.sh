# Shared by the bench scripts (sourced, not run): `source "$(dirname "$0")/lib.sh"` right after
# `set -euo pipefail`. It moves to the repository root (so relative binaries and studies resolve
# from there), makes a scratch directory $out that is removed on exit, and provides the parsing of
# `theo sweep`'s summary line "flew N cases in T (R traj/s, ... writing W% ...)".
cd "$(dirname "${BASH_SOURCE[0]}")/.."
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# The thesis's Table 2.4 grid, the sweep most benchmarks fly.
table_2_4=studies/sweeps/table_2_4_validation.toml
# Extra launcher options mpirun needs when the benchmark runs as root.
mpirun_root=(); [ "$(id -u)" -eq 0 ] && mpirun_root=(--allow-run-as-root)

# Sets the array `sets` to the --set restricting the stage-1 propellant axis to the TOML array
# $1 (a stated fraction of the grid); empty when $1 is empty (the whole axis).
stage1_slice() {
  sets=()
  if [ -n "$1" ]; then sets=(--set "sweep.axes.stage1_propellant_kg={values=$1}"); fi
}

# The "flew" line of the sweep log $1; fails the script when the sweep printed none.
flew_line() { grep '^flew' "$1"; }
# Cases flown, trajectories per second and the writing share [%] of the sweep log $1.
flew_cases() { flew_line "$1" | sed -E 's/flew ([0-9]+) cases.*/\1/'; }
flew_rate() { flew_line "$1" | sed -E 's/.*\(([0-9]+) traj\/s.*/\1/'; }
flew_writing() { flew_line "$1" | sed -E 's/.*writing ([0-9.]+)%.*/\1/'; }

# "machine: 2 cores, <CPU model>, <kernel>; load <1, 5, 15 min>": the first line of every report.
machine_line() {
  echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(uname -r);" \
       "load $(cut -d' ' -f1-3 /proc/loadavg)"
}

# Prints the path of a copy of the Table 2.4 study for an engine older than its newest keys (the
# issue's engine 9bab449): without `integrator.relative_tolerance_after_boosters` (which such an
# engine would refuse as unknown), its `base` made absolute so the copy resolves from $out.
old_engine_study() {
  local dir
  dir=$(cd "$(dirname "$table_2_4")" && pwd)
  sed -e '/^relative_tolerance_after_boosters[ =]/d' -e "s#^base = \"\\(.*\\)\"#base = \"$dir/\\1\"#" \
    "$table_2_4" >"$out/old_engine_study.toml"
  echo "$out/old_engine_study.toml"
}
