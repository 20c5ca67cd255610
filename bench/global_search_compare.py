#!/usr/bin/python3
"""Compares the global searches of `theo optimize` (pagmo2 CMA-ES and SADE, each followed by the SLSQP
polish) on library studies, three seeds each, in one run: the answer (GLOW), its spread over seeds,
how often it is feasible, and what it costs (trajectories, wall time on 2 threads).

Usage: /usr/bin/python3 bench/global_search_compare.py build/theo [study ...]
(default: A, C 130 t, D 130 t, E 130 t, G and the main job config_a_optimize)."""
import os, subprocess, sys, tempfile, time

import h5py

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
DEFAULT = ["configurations/config_a_upgraded", "configurations/config_c_m550_130t", "configurations/config_d_p80_130t",
           "configurations/config_e_two_stage_130t", "configurations/config_g_rsrm_v_1p5_stage",
           "optimize/config_a_optimize"]
theo = sys.argv[1]
studies = sys.argv[2:] or [os.path.join(ROOT, "studies", s + ".toml") for s in DEFAULT]
out = tempfile.mkdtemp(prefix="theo_global_")
print("| Study | Global search | GLOW kg (seed 1) | Spread over seeds 1-3 | Feasible | Trajectories (mean) | Wall s (mean) |")
print("|---|---|---:|---:|---:|---:|---:|")
for study in studies:
    name = os.path.basename(study)[:-5]
    for algorithm in ("cmaes", "sade"):
        glows, feasible, flights, walls = [], 0, 0, 0.0
        for seed in (1, 2, 3):
            h5 = os.path.join(out, f"{name}_{algorithm}_{seed}.h5")
            start = time.time()
            r = subprocess.run([theo, "optimize", study, "-o", h5, "--threads", "2", "--seed", str(seed), "--overwrite",
                                "--set", f"optimize.global={algorithm}"], capture_output=True, text=True)
            walls += time.time() - start
            if r.returncode != 0:
                sys.exit(f"{name}: exit {r.returncode}: {r.stderr}")
            with h5py.File(h5, "r") as f:
                glows.append(float(f["best/result/glow_kg"][0]))
                feasible += int(f.attrs["best_feasible"])
                flights += int(f.attrs["trajectories"])
        spread = (max(glows) - min(glows)) / min(glows) * 100
        print(f"| {name} | {algorithm} | {glows[0]:,.0f} | {spread:.3f} % | {feasible}/3 | {flights / 3:,.0f} | "
              f"{walls / 3:.1f} |", flush=True)
