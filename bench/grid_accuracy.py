#!/usr/bin/env python3
"""The whole Table 2.4 grid at the study's tolerance against the same grid flown tighter
(issue 10: burnout within 1 % of the success band, "worst case reported").

Usage: /usr/bin/python3 bench/grid_accuracy.py [THEO_BINARY] [OUT_DIR] [REFERENCE_RTOL]

Sweeps studies/sweeps/table_2_4_validation.toml twice with `theo sweep` (all cores): as the study
sets the integrator, and with relative tolerance REFERENCE_RTOL (default 1e-9) throughout, booster
phase and after. Compares every case whose tighter flight burns out above 100 km (the others fall
back into the atmosphere: ill-conditioned, see bench/README.md) in units of the accuracy goal
(20 m, 0.38 m/s, 0.005 deg), and counts the cases whose status, target class or shroud jettison
(jettisoned or not) differ. The random samples of bench_accuracy fly a 1e-12 reference but see
200-400 cases; this sees all 694,980, against a reference whose own error is a small fraction of
the goal (1e-8 is within 0.3 of it on the samples, and the error falls ~5x per decade).
"""
import os
import subprocess
import sys

import h5py
import numpy as np

THEO = sys.argv[1] if len(sys.argv) > 1 else "build/theo"
OUT = sys.argv[2] if len(sys.argv) > 2 else "/tmp"
REFERENCE_RTOL = sys.argv[3] if len(sys.argv) > 3 else "1e-9"
STUDY = "studies/sweeps/table_2_4_validation.toml"
GOAL = {"altitude_m": 20.0, "inertial_speed_m_s": 0.38, "inertial_fpa_rad": np.radians(0.005)}
HIGH_BURNOUT_M = 100e3


def sweep(path, extra):
    out = subprocess.run([THEO, "sweep", STUDY, "-o", path, "--overwrite", "--yes"] + extra,
                         capture_output=True, text=True, check=True).stdout
    return next(line for line in out.splitlines() if line.startswith("flew"))


def main():
    study_h5 = os.path.join(OUT, "grid_accuracy_study.h5")
    reference_h5 = os.path.join(OUT, "grid_accuracy_reference.h5")
    print("study setting:", sweep(study_h5, []))
    print(f"reference, rtol {REFERENCE_RTOL} throughout:",
          sweep(reference_h5, ["--set", f"integrator.relative_tolerance={REFERENCE_RTOL}",
                               "--set", f"integrator.relative_tolerance_after_boosters={REFERENCE_RTOL}"]))
    with h5py.File(study_h5, "r") as fs, h5py.File(reference_h5, "r") as fr:
        a, r = fs["cases"], fr["cases"]
        high = (r["status"][:] == 0) & (r["altitude_m"][:] > HIGH_BURNOUT_M)
        worst = np.zeros(len(high))
        for key, goal in GOAL.items():
            worst = np.maximum(worst, np.where(high, np.abs(a[key][:] - r[key][:]) / goal, 0.0))
        case = int(np.argmax(worst))
        jettisoned = [np.isfinite(x["shroud_jettison_s"][:]) for x in (a, r)]
        print(f"burnouts above 100 km: {int(high.sum())} of {len(high)} cases")
        print(f"worst error {worst[case]:.3f} of the goal (case {case}); "
              f"above 0.5: {int((worst > 0.5).sum())}, above 1: {int((worst > 1.0).sum())}; "
              f"99.9th percentile {np.percentile(worst[high], 99.9):.3f}")
        print(f"status differs: {int((a['status'][:] != r['status'][:]).sum())}, "
              f"target class differs: {int((a['target_class'][:] != r['target_class'][:]).sum())}, "
              f"shroud jettisoned in one only: {int((jettisoned[0] != jettisoned[1]).sum())}")
        print(f"rhs evaluations / trajectory: {a['rhs_evaluations'][:].mean():.1f} "
              f"(reference {r['rhs_evaluations'][:].mean():.1f})")


if __name__ == "__main__":
    main()
