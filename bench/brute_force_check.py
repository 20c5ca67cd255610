#!/usr/bin/python3
"""Brute force against the optimizer (issue 26 target): a grid of >= 100,000 designs over the whole box
of the main job's [optimize.variables] (studies/optimize/config_a_optimize.toml: 7 values per
variable, 7^6 = 117,649 flights, `theo sweep`), then SLSQP from its best 16 cases (`theo optimize
--seeds`, no global search), against `theo optimize` of the study as shipped (CMA-ES, then SLSQP).
The optimizer passes when neither the grid's lightest case within the limits and on target nor the
16 polished runs is lighter than its answer by more than 0.1 %.

Usage: /usr/bin/python3 bench/brute_force_check.py build/theo"""
import os, subprocess, sys, tempfile, time

import h5py
import numpy as np

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
STUDY = os.path.join(ROOT, "studies", "optimize", "config_a_optimize.toml")
VARIABLES = {  # the study's bounds ([optimize.variables])
    "vehicle.stage1.propellant_mass_kg": (8.0e5, 1.6e6),
    "vehicle.stage2.propellant_mass_kg": (3.0e5, 9.0e5),
    "pitch.primary.rate_deg_s": (-0.65, -0.1),
    "pitch.secondary[3].rate_deg_s": (-0.4, 0.0),
    "pitch.secondary[1].rate_deg_s": (-0.2, 0.05),
    "pitch.secondary[2].rate_deg_s": (-0.17, -0.04),
}
theo = sys.argv[1]
tmp = tempfile.mkdtemp(prefix="theo_brute_")
axes = "\n".join(f'"{k}" = {{ min = {lo!r}, max = {hi!r}, step = {(hi - lo) / 6!r} }}' for k, (lo, hi) in VARIABLES.items())
study = os.path.join(tmp, "grid.toml")
with open(study, "w") as f:
    f.write(f'[study]\nname = "brute_force_grid"\nbase = "{STUDY}"\nremove = ["sweep"]\n\n[sweep]\ncase_limit = 200000\n\n[sweep.axes]\n{axes}\n')


def timed(args):
    start = time.time()
    r = subprocess.run([theo] + args, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"theo {' '.join(args)}: exit {r.returncode}\n{r.stderr}")
    return time.time() - start


grid_s = timed(["sweep", study, "-o", os.path.join(tmp, "grid.h5"), "--threads", "2"])
with h5py.File(os.path.join(tmp, "grid.h5"), "r") as f:
    cases = f["cases"]["glow_kg"].shape[0]
    min_glow = f["top/min_glow/result/glow_kg"][0] if "top/min_glow" in f else np.nan
polish_s = timed(["optimize", STUDY, "-o", os.path.join(tmp, "polish.h5"), "--seeds", os.path.join(tmp, "grid.h5"),
                  "--top", "16", "--set", "optimize.global=none", "--threads", "2"])
global_s = timed(["optimize", STUDY, "-o", os.path.join(tmp, "global.h5"), "--threads", "2"])
with h5py.File(os.path.join(tmp, "polish.h5"), "r") as f:
    runs = f["runs"]
    feasible = runs["feasible"][()] == 1
    polished = float(np.min(runs["objective"][()][feasible])) if feasible.any() else np.nan
    n_feasible = int(feasible.sum())
with h5py.File(os.path.join(tmp, "global.h5"), "r") as f:
    answer = float(f["best/result/glow_kg"][0])
    answer_ok = bool(f.attrs["best_feasible"])
lighter = [x for x in (min_glow, polished) if np.isfinite(x) and x < answer * (1 - 1e-3)]
print(f"grid: {cases:,} cases in {grid_s:.1f} s; lightest successful within limits: "
      f"{'none' if not np.isfinite(min_glow) else f'{min_glow:,.0f} kg'}")
print(f"SLSQP from its best 16: {n_feasible} feasible, lightest {polished:,.0f} kg ({polish_s:.1f} s)")
print(f"theo optimize (CMA-ES + SLSQP): {answer:,.0f} kg, feasible {answer_ok} ({global_s:.1f} s)")
print("met: nothing lighter than the optimizer's answer by more than 0.1 %" if answer_ok and not lighter
      else f"NOT met: lighter designs {lighter}")
sys.exit(0 if answer_ok and not lighter else 1)
