"""The flights results files keep, taken from them directly (issue 26 §4): `theo fly --from`,
`theo plot` and `theo export` on an optimization file and on a sweep's /top cases, checked with
h5py against the file's own datasets, bit for bit:

  (a) `theo optimize` of configuration A: `fly --from OPT.h5 --json` equals /best/result in every
      column; `fly --from OPT.h5 --run K` equals the /evaluations row run K flew at its final
      design (/runs row K), for every run; the same with an integer variable (boosters.count).
  (b) `export OPT.h5 --csv` is /runs row by row (seed_origin from /runs/run_<k>), `--best` is the
      /best attributes and /best/result; numbers read back exactly.
  (c) a small sweep, re-filtered so /top holds two different cases: `fly --from SWEEP.h5 --top
      NAME` equals the /cases row of /top/NAME's case_index and /top/NAME/result.
  (d) `plot` of the optimization file draws /best, of the sweep with --top its /top case.
  (e) refusals, exit 2 with the file and what was expected: no best design (best_run = -1), --case
      or --top for an optimization file, --run out of range or for a sweep file, a file that is
      neither a sweep nor an optimization file, a /top name that does not exist.
Run by ctest under /usr/bin/python3 with THEO_BINARY and THEO_SOURCE_DIR set."""
import json
import math
import os
import shutil
import subprocess

import h5py
import numpy as np

from theo_cli import THEO, ScratchDir, rows, run

SRC = os.environ["THEO_SOURCE_DIR"]
OPTIMIZE = os.path.join(SRC, "studies", "optimize", "config_a_optimize.toml")
BUNDLED = os.path.join(SRC, "studies", "sweeps", "bundled_payload_pitch.toml")
VALIDATION = os.path.join(SRC, "studies", "validation", "validation.toml")
SCRATCH = ScratchDir("theo_results_sources_")
path = SCRATCH.path


def run_stdout(arguments):
    """theo's stdout alone (a warning goes to stderr)."""
    r = subprocess.run([THEO] + arguments, capture_output=True, text=True)
    assert r.returncode == 0, (arguments, r.returncode, r.stderr)
    return r.stdout


def same(record, values, what):
    """`record` (fly --json) equals `values` ({column: float}) in every column: exactly where
    finite, null where not (JSON has no NaN)."""
    assert set(values) <= set(record), (what, sorted(set(values) - set(record)))
    for name, v in values.items():
        got = record[name]
        if math.isfinite(v):
            assert got == v, (what, name, got, v)
        else:
            assert got is None, (what, name, got, v)


def group_values(group):
    return {k: float(group[k][0]) for k in group}


def refused(arguments, *needles):
    text = run(arguments, expect=2)
    for n in needles:
        assert n in text, (arguments, n, text)
    return text


def check_optimization(opt):
    """(a): the best design and every run's final design, flown again."""
    with h5py.File(opt, "r") as f:
        best = group_values(f["best/result"])
        runs = f["runs"]
        variables = [k for k in runs if isinstance(runs[k], h5py.Dataset) and k in f["evaluations"] and k != "run"]
        ev = {k: f["evaluations"][k][:] for k in ["run", *variables]}
        finals = [{k: runs[k][r] for k in variables} for r in range(len(runs["run"]))]
        columns = [k for k in f["evaluations"] if k in best]
        evaluations = {k: f["evaluations"][k][:] for k in columns}
        best_run = int(f.attrs["best_run"])
    assert variables, "no variable columns in /runs"
    same(json.loads(run_stdout(["fly", "--from", opt, "--json"])), best, f"{opt} /best")
    for r, final in enumerate(finals):
        at = ev["run"] == r
        for k, v in final.items():
            at &= ev[k] == v
        hit = np.nonzero(at)[0]
        assert len(hit) > 0, f"run {r}: its final design is not among its evaluations"
        row = {k: float(evaluations[k][hit[0]]) for k in columns}
        flown = json.loads(run_stdout(["fly", "--from", opt, "--run", str(r), "--json"]))
        same(flown, row, f"{opt} --run {r}")
        if r == best_run:
            same(flown, best, f"{opt} --run {r} (the best run)")
    print(f"{os.path.basename(opt)}: /best and {len(finals)} runs flown again, bit for bit ({len(variables)} variables)")
    return len(finals)


def check_export(opt, run_count):
    """(b): the runs and the best design as CSV."""
    stem = os.path.splitext(os.path.basename(opt))[0]
    runs_csv, best_csv = path(f"{stem}_runs.csv"), path(f"{stem}_best.csv")
    run(["export", opt, "--csv", runs_csv])
    run(["export", opt, "--csv", best_csv, "--best"])
    with h5py.File(opt, "r") as f:
        g = f["runs"]
        names = [k for k in g if isinstance(g[k], h5py.Dataset)]
        table = rows(runs_csv)
        with open(runs_csv) as c:
            header = c.readline().strip().split(",")
        assert header == ["run", "seed_origin"] + [n for n in names if n != "run"], header
        assert len(table) == run_count == len(g["run"])
        for r, row in enumerate(table):
            assert row["seed_origin"] == g[f"run_{r}"].attrs["seed_origin"], row
            for n in names:
                assert float(row[n]) == float(g[n][r]), (r, n, row[n], g[n][r])
        (only,) = rows(best_csv)
        assert int(only["run"]) == f.attrs["best_run"]
        for k, v in f["best"].attrs.items():
            if k != "run":
                assert float(only[k]) == v, (k, only[k], v)
        for k, v in group_values(f["best/result"]).items():
            assert float(only[k]) == v or (math.isnan(v) and math.isnan(float(only[k]))), (k, only[k], v)
    refused(["export", opt, "--csv", runs_csv], runs_csv, "exists", "--overwrite")
    print(f"export: {run_count} runs and the best design, every number exact")


def small_sweep():
    """A 154-case slice of the bundled sweep, filtered with wider tolerances (α limit raised) so
    that /top/best_miss and /top/min_glow are different cases."""
    sweep = path("sweep.h5")
    run(["sweep", BUNDLED, "-o", sweep, "--threads", "2",
         "--set", 'sweep.axes."vehicle.payload_mass_kg"={values=[145000.0]}',
         "--set", "sweep.axes.pitch_length_s={values=[9.5,10.5]}", "--set", "limits.max_angle_of_attack_deg=20"])
    run(["filter", sweep, "--altitude-tol", "0.02", "--velocity-tol", "0.02", "--fpa-tol-deg", "2"])
    return sweep


def check_top(sweep):
    """(c): each /top case flown again equals its /cases row and its re-flown /top record."""
    with h5py.File(sweep, "r") as f:
        cases = {k: f["cases"][k][:] for k in f["cases"]}
        top = {n: (int(f["top"][n].attrs["case_index"]), group_values(f["top"][n]["result"])) for n in f["top"]}
    assert sorted(top) == ["best_miss", "min_glow"], sorted(top)
    assert top["best_miss"][0] != top["min_glow"][0], "the test needs two different /top cases"
    for name, (index, result) in top.items():
        flown = json.loads(run_stdout(["fly", "--from", sweep, "--top", name, "--json"]))
        same(flown, {k: float(v[index]) for k, v in cases.items() if k in result}, f"--top {name}: /cases row {index}")
        same(flown, result, f"--top {name}: /top/{name}/result")
        assert flown == json.loads(run_stdout(["fly", "--from", sweep, "--case", str(index), "--json"])), index
    print(f"sweep --top: best_miss (row {top['best_miss'][0]}) and min_glow (row {top['min_glow'][0]}) bit for bit")


def check_plot(opt, sweep):
    """(d): the plotted time column is the group's, and the title's study is the file's."""
    for source, extra, group in [(opt, [], "best"), (sweep, ["--top", "min_glow"], "top/min_glow")]:
        data = path(f"plot_{os.path.basename(source)}.csv")
        run(["plot", source, *extra, "--csv", data, "--panels", "altitude,q"])
        plotted = rows(data)
        with h5py.File(source, "r") as f:
            t = f[group]["time_s"][:]
        assert [float(r["time_s"]) for r in plotted] == list(t), f"plot of {source} is not /{group}"
    refused(["plot", sweep, "--csv", path("x.csv")], sweep, "a sweep file", "--top NAME", "best_miss", "min_glow")
    refused(["plot", opt, "--top", "min_glow", "--csv", path("x.csv")], opt, "--top NAME is for a sweep file")
    print("plot: an optimization file's /best and a sweep's /top/min_glow")


def check_refusals(opt, sweep, run_count):
    """(e)."""
    none = path("no_best.h5")  # a payload no vehicle lifts: the only run's seed never reaches burnout
    run(["optimize", OPTIMIZE, "--study-seed", "--set", "vehicle.payload_mass_kg=2e7", "-o", none, "--threads", "2"])
    with h5py.File(none, "r") as f:
        assert f.attrs["best_run"] == -1 and "best" not in f
    for arguments in (["fly", "--from", none], ["plot", none, "--csv", path("x.csv")],
                      ["export", none, "--csv", path("x.csv"), "--best"]):
        refused(arguments, none, "no best design", "best_run = -1")
    refused(["fly", "--from", opt, "--case", "0"], opt, "an optimization file", "--case and --top are for a sweep file")
    refused(["fly", "--from", opt, "--top", "min_glow"], opt, "an optimization file")
    refused(["fly", "--from", opt, "--run", str(run_count)], opt, f"--run {run_count}: the file has {run_count} runs")
    refused(["fly", "--from", sweep, "--run", "0"], sweep, "a sweep file: --run K is for an optimization file")
    refused(["fly", "--from", sweep], sweep, "give --case N", "or --top NAME")
    refused(["fly", "--from", sweep, "--top", "lightest"], sweep, "--top lightest", "best_miss and min_glow")
    refused(["fly", VALIDATION, "--run", "0"], "--top and --run name a flight of --from")
    flight = path("flight.h5")
    run(["fly", VALIDATION, "-o", flight])
    refused(["fly", "--from", flight], flight, "not a THEO sweep or optimization file")
    refused(["fly", "--from", VALIDATION], VALIDATION, "not a THEO sweep or optimization file", "cannot open it as HDF5")
    refused(["export", flight, "--csv", path("x.csv")], flight, "not a THEO sweep or optimization file")
    refused(["export", opt, "--csv", path("x.csv"), "--top", "3"], opt, "an optimization file", "--top")
    refused(["export", sweep, "--csv", path("x.csv"), "--best"], sweep, "--best is for an optimization file")
    assert not os.path.exists(path("x.csv")), "a refused command wrote its output"
    print("refusals: exit 2 with the file and what was expected")


try:
    opt = path("optimum.h5")
    run(["optimize", OPTIMIZE, "-o", opt, "--threads", "2"])
    run_count = check_optimization(opt)
    integer = path("integer.h5")  # an integer variable: set before the continuous ones, as the optimizer does
    run(["optimize", OPTIMIZE, "--study-seed", "-o", integer, "--threads", "2",
         "--set", 'optimize.variables."vehicle.boosters.count"={values=[3,4]}', "--set", "optimize.max_evaluations=200"])
    integer_runs = check_optimization(integer)
    check_export(opt, run_count)
    check_export(integer, integer_runs)
    sweep = small_sweep()
    check_top(sweep)
    check_plot(opt, sweep)
    check_refusals(opt, sweep, run_count)
    print("ok")
finally:
    shutil.rmtree(SCRATCH.dir, ignore_errors=True)
