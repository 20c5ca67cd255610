"""tools/plot/plot_optimize.py on a real `theo optimize` file: the picture is written and its CSV holds
exactly the solver iterates of /evaluations (gradient == 0, per run, in order) with each run's history
violation; the optimum is the lightest feasible iterate GLOW to the solver's step tolerance."""
import os
import subprocess
import tempfile

import h5py
import numpy as np

from theo_cli import check_png, rows as csv_rows, run

SOURCE = os.environ["THEO_SOURCE_DIR"]

tmp = tempfile.mkdtemp(prefix="theo_plot_optimize_")
h5 = os.path.join(tmp, "opt.h5")
# The study's own seed sweep and its best seeds (the main job's run): several runs in one file.
run(["optimize", os.path.join(SOURCE, "studies/optimize/config_a_optimize.toml"), "-o", h5])
png, table = os.path.join(tmp, "opt.png"), os.path.join(tmp, "opt.csv")
subprocess.run(["/usr/bin/python3", os.path.join(SOURCE, "tools/plot/plot_optimize.py"), h5, "-o", png,
                "--csv", table], check=True)
check_png(png)
rows = csv_rows(table)
with h5py.File(h5, "r") as f:
    ev = f["evaluations"]
    runs = sorted({int(r["run"]) for r in rows})
    # The local runs (the global searches' are generations, not solver calls: not drawn).
    local = [int(k[4:]) for k in f["runs"] if k.startswith("run_") and f["runs"][k].attrs["method"] == "slsqp"]
    assert runs == sorted(local) and len(runs) > 1, runs
    for k in runs:
        calls = (ev["run"][:] == k) & (ev["gradient"][:] == 0)
        glow = ev["glow_kg"][:][calls]
        violation = f[f"runs/run_{k}/history/violation"][:]
        mine = [r for r in rows if int(r["run"]) == k]
        assert len(mine) == glow.size == violation.size > 0
        assert np.array_equal([float(r["glow_kg"]) for r in mine], glow)
        assert np.array_equal([float(r["violation"]) for r in mine], violation)
    best_run = int(f["best"].attrs["run"])
    best = float(f["best/result/glow_kg"][0])
    glow = ev["glow_kg"][:][(ev["run"][:] == best_run) & (ev["gradient"][:] == 0)]
    violation = f[f"runs/run_{best_run}/history/violation"][:]
feasible = glow[violation == 0.0]
assert feasible.size > 0 and abs(feasible.min() - best) <= 1e-6 * best, (feasible.min(), best)
print("plot_optimize: ok")
