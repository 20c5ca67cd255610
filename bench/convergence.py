#!/usr/bin/env python3
"""Burnout convergence as the integrator tolerances are tightened together (issue 7 §2).

Usage: /usr/bin/python3 bench/convergence.py [THEO_BINARY] [STUDY.toml ...]

Flies each study with `theo fly --json`, with the relative tolerance and the absolute tolerances
(position, velocity, mass) scaled down by the same factor from the defaults (1e-8; 1e-3 m,
1e-6 m/s, 1e-3 kg), and prints a Markdown table of the burnout altitude, inertial speed and
flight-path angle differences to the tightest run, with the max-q and max-alpha figures.
"""
import json
import subprocess
import sys

THEO = sys.argv[1] if len(sys.argv) > 1 else "build/theo"
STUDIES = sys.argv[2:] or ["studies/validation/validation.toml",
                           "studies/configurations/config_a_upgraded.toml"]
DEFAULT_RTOL = 1e-8
DEFAULT_ATOL = {"position_tolerance_m": 1e-3, "velocity_tolerance_m_s": 1e-6, "mass_tolerance_kg": 1e-3}
SCALES = [1e2, 1e1, 1.0, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5]  # rtol 1e-6 ... 1e-13


def fly(study, scale):
    sets = [f"integrator.relative_tolerance={DEFAULT_RTOL * scale:g}"]
    sets += [f"integrator.{k}={v * scale:g}" for k, v in DEFAULT_ATOL.items()]
    cmd = [THEO, "fly", study, "--json"] + [a for s in sets for a in ("--set", s)]
    return json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)


for study in STUDIES:
    runs = [(s, fly(study, s)) for s in SCALES]
    ref = runs[-1][1]
    print(f"\n{study} (reference: the last row)\n")
    print("| rtol | atol r / v / m | steps | Δh m | Δv m/s | Δγ deg | max q Pa | max α deg |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|")
    for s, r in runs:
        dh = abs(r["altitude_m"] - ref["altitude_m"])
        dv = abs(r["inertial_speed_m_s"] - ref["inertial_speed_m_s"])
        dg = abs(r["inertial_fpa_rad"] - ref["inertial_fpa_rad"]) * 57.29577951308232
        atol = " / ".join(f"{v * s:.0e}" for v in DEFAULT_ATOL.values())
        print(f"| {DEFAULT_RTOL * s:.0e} | {atol} | {r['steps']} | {dh:.3f} | {dv:.5f} | {dg:.2e} | "
              f"{r['max_dynamic_pressure_pa']:.2f} | {r['max_alpha_rad'] * 57.29577951308232:.4f} |")
