#!/usr/bin/env bash
# Optimizer benchmark (issue 8, Performance): configuration A (studies/optimize/config_a_optimize.toml)
#   1. from the thesis's design values (Table 7.8 case a11, --study-seed) to a converged optimum
#   2. from scratch: the study's coarse seed sweep (240 cases), then its best 4 cases optimized
# on 2 threads; prints trajectories flown, wall time and the optimum of each. Targets: 1. <= 5 s,
# 2. <= 60 s. Usage: bench/bench_optimize.sh [build/theo]
set -euo pipefail
theo=${1:-build/theo}
study="$(dirname "$0")/../studies/optimize/config_a_optimize.toml"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for mode in study-seed scratch; do
  flag=(); [ "$mode" = study-seed ] && flag=(--study-seed)
  start=$(date +%s.%N)
  "$theo" optimize "$study" -o "$out/$mode.h5" --threads 2 "${flag[@]}" > "$out/$mode.log" 2>&1
  end=$(date +%s.%N)
  /usr/bin/python3 - "$out/$mode.h5" "$mode" "$start" "$end" <<'PY'
import sys, h5py
f = h5py.File(sys.argv[1], "r")
runs = f["runs"]
best = f["best"]["result"]
print(f"{sys.argv[2]}: process wall {float(sys.argv[4]) - float(sys.argv[3]):.2f} s, optimizer wall "
      f"{f.attrs['wall_time_s']:.2f} s, trajectories {f.attrs['trajectories']}, runs {runs['run'].shape[0]}, "
      f"converged {int((runs['termination'][:] == 0).sum())}, best feasible {f.attrs['best_feasible']}, "
      f"GLOW {best['glow_kg'][0]:.0f} kg, altitude miss {best['altitude_miss_m'][0]:.2f} m, "
      f"speed miss {best['speed_miss_m_s'][0]:.4f} m/s, FPA miss {best['fpa_miss_rad'][0] * 57.29577951308232:.5f} deg")
PY
done
