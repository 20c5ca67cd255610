#!/usr/bin/python3
"""Runs `theo optimize` on every study of the configuration library and prints the markdown table of
docs/configurations.md ("THEO's optimum"). Usage: bench/configurations_optimum.py build/theo"""
import glob, os, subprocess, sys, tempfile, time

import h5py
import numpy as np

PSF = 47.88025898033584  # Pa per psf (engine/core/units.hpp)
DEG = np.pi / 180.0
theo = sys.argv[1] if len(sys.argv) > 1 else "build/theo"
root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
out = tempfile.mkdtemp()
print("| Study | GLOW kg | Propellant t (S1 / S2; · fixed) | Status | Burnout (alt km, v miss m/s, FPA °) "
      "| max q psf / α ° / q·α deg·psf | Flights | Wall s |")
print("|---|---|---|---|---|---|---|---|")
for study in sorted(glob.glob(os.path.join(root, "studies/configurations/*.toml"))):
    name = os.path.basename(study)[:-5]
    h5 = os.path.join(out, name + ".h5")
    start = time.time()
    run = subprocess.run([theo, "optimize", study, "-o", h5, "--threads", "2"], capture_output=True, text=True)
    wall = time.time() - start
    if run.returncode != 0:
        print(f"| {name} | error (exit {run.returncode}) | | | | | | {wall:.1f} |")
        continue
    with h5py.File(h5, "r") as f:
        r = {k: float(f["best/result"][k][0]) for k in f["best/result"]}
        attrs = dict(f["best"].attrs)
        status = "feasible" if f.attrs["best_feasible"] else "INFEASIBLE (closest miss)"
        flights = int(f.attrs["trajectories"])
    def prop(key):
        return f"{attrs[key] / 1000:.1f}" if key in attrs else "·"
    print(f"| {name} | {r['glow_kg']:,.0f} | {prop('vehicle.stage1.propellant_mass_kg')} / "
          f"{prop('vehicle.stage2.propellant_mass_kg')} | {status} | {r['altitude_m'] / 1000:.2f}, "
          f"{r['speed_miss_m_s']:+.2f}, {r['inertial_fpa_rad'] / DEG:+.4f} | "
          f"{r['max_dynamic_pressure_pa'] / PSF:.1f} / {r['max_alpha_rad'] / DEG:.2f} / "
          f"{r['max_q_alpha_pa_rad'] / PSF / DEG:.0f} | {flights} | {wall:.1f} |")
