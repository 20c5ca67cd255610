"""`theo sweep` / `theo filter` / `theo export` / `theo fly --case` end to end, checked with h5py and
numpy against expectations derived here, not by THEO:

  (a) --threads 1 and --threads 2 (another chunk size) give bitwise identical /cases and /grid;
      the axis columns are the Cartesian product (first axis outermost); every /cases dataset
      carries units and description; SHUFFLE and DEFLATE filters (h5dump -H -p).
  (b) sampled rows equal `theo fly --from results.h5 --case N --json` and
      `theo fly STUDY --case N --json` bit for bit.
  (c) /filter equals a numpy recomputation of the thesis rule (§2.5.1) from all rows; `theo filter`
      with other tolerances replaces it consistently; /top/min_glow and /top/best_miss are the
      right rows and their re-flown results equal the /cases rows.
  (d) SIGKILL at random moments, then --resume until complete: /cases identical to an
      uninterrupted run; SIGINT: exit 130, a resume hint, committed rows valid, resumable.
  (e) an h5py SWMR reader during a sweep sees a non-decreasing row count, case_index[k] == k and
      rows equal to the final file's.
  (f) refusals (exit 2, precise messages) and CSV export.

Run by ctest under /usr/bin/python3 with THEO_BINARY and THEO_SOURCE_DIR set. Set
THEO_TEST_SEED to replay the random kill times (the seed is printed)."""
import csv
import json
import math
import os
import random
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np

from theo_cli import committed_rows, wait_for_rows

THEO = os.environ["THEO_BINARY"]
SRC = os.environ["THEO_SOURCE_DIR"]
VALIDATION = os.path.join(SRC, "studies", "validation", "validation.toml")
TABLE_2_4 = os.path.join(SRC, "studies", "sweeps", "table_2_4_validation.toml")

# The small study: 3 x 8 x 7 x 2 = 336 cases around the bundled study's successes, with an
# alpha limit relaxed and a q*alpha limit tight enough that only some successes respect it.
PAYLOAD = ["143000.0", "144000.0", "145000.0"]
LENGTH = ["9.5", "10.5", "11.5", "12.5", "13.5", "14.5", "15.5", "16.5"]          # 9.5..16.5 by 1
RATE = ["-0.39", "-0.40", "-0.41", "-0.42", "-0.43", "-0.44", "-0.45"]            # by -0.01
SECONDARY = ["-0.15", "-0.16"]
AXES = ["vehicle.payload_mass_kg", "pitch.primary.duration_s", "pitch.primary.rate_deg_s",
        "pitch.secondary[3].rate_deg_s"]
SMALL_STUDY = f"""[study]
name = "cli_sweep_small"
base = "{VALIDATION}"

[limits]
max_angle_of_attack_deg = 30.0
max_q_alpha_deg_psf = 146.2

[sweep]
case_limit = 1000

[sweep.axes]
"vehicle.payload_mass_kg" = {{ values = [{", ".join(PAYLOAD)}] }}
pitch_length_s = {{ min = 9.5, max = 16.5, step = 1.0 }}
pitch_rate_deg_s = {{ min = -0.39, max = -0.45, step = -0.01 }}
"pitch.secondary[3].rate_deg_s" = {{ values = [{", ".join(SECONDARY)}] }}
"""
N_SMALL = len(PAYLOAD) * len(LENGTH) * len(RATE) * len(SECONDARY)

# Table 2.4 restricted with --set to 2 x 4 x 27 x 7 x 13 = 19,656 cases (a few seconds).
BIG_SETS = ["sweep.axes.pitch_start_s={values=[8.7,12.7]}",
            "sweep.axes.pitch_length_s={values=[4.5,8.5,12.5,15.5]}",
            "sweep.axes.stage1_propellant_kg={values=[700000.0,750000.0,800000.0,850000.0,"
            "900000.0,950000.0,1000000.0]}",
            # Tighter than the study's (1e-7, 1e-6 after booster separation), so that this grid
            # still runs for ~2 s on one thread: the interrupt tests below need it running.
            "integrator.relative_tolerance=1e-8", "integrator.relative_tolerance_after_boosters=1e-8"]
N_BIG = 2 * 4 * 27 * 7 * 13

DEG = math.pi / 180.0
TMP = tempfile.mkdtemp(prefix="theo_sweep_cli_")


def path(name):
    return os.path.join(TMP, name)


def theo(*args, timeout=300):
    return subprocess.run([THEO, *args], capture_output=True, text=True, timeout=timeout)


def ok(*args):
    r = theo(*args)
    assert r.returncode == 0, f"theo {' '.join(args)}: exit {r.returncode}\n{r.stdout}\n{r.stderr}"
    return r


def refused(args, *needles):
    """`theo args` must exit 2 with every needle in stderr."""
    r = theo(*args)
    assert r.returncode == 2, f"theo {' '.join(args)}: exit {r.returncode}, expected 2\n{r.stdout}\n{r.stderr}"
    for n in needles:
        assert n in r.stderr, f"theo {' '.join(args)}: {n!r} not in stderr:\n{r.stderr}"
    return r


def big_args(out, *more):
    a = ["sweep", TABLE_2_4, "-o", out]
    for s in BIG_SETS:
        a += ["--set", s]
    return a + list(more)


def bits(x):
    return struct.pack("<d", float(x))


def read_cases(p):
    with h5py.File(p, "r") as f:
        return {k: f["cases"][k][:] for k in f["cases"]}


def same_cases(a, b, what):
    assert sorted(a) == sorted(b), f"{what}: columns differ"
    for k in a:
        assert a[k].dtype == b[k].dtype, f"{what}: {k} dtype {a[k].dtype} vs {b[k].dtype}"
        assert a[k].shape == b[k].shape, f"{what}: {k} shape {a[k].shape} vs {b[k].shape}"
        # Bitwise (NaN positions and payloads included).
        if a[k].tobytes() != b[k].tobytes():
            diff = [i for i in range(len(a[k])) if a[k][i:i + 1].tobytes() != b[k][i:i + 1].tobytes()]
            raise AssertionError(f"{what}: column {k} differs at rows {diff[:10]} ({len(diff)} rows)")


# ---------------------------------------------------------------------------------------------
# Thesis filter (§2.5.1), computed here from the burnout columns.

def thesis_filter(c, alt=0.005, vel=0.005, fpa_deg=0.5, partial=(-2.0, 5.0)):
    burnout = c["status"] == 0
    success = (burnout & (np.abs(c["altitude_miss_m"]) <= alt * c["target_altitude_m"])
               & (np.abs(c["speed_miss_m_s"]) <= vel * c["target_speed_m_s"])
               & (np.abs(c["fpa_miss_rad"]) <= fpa_deg * DEG))
    fpa = c["fpa_miss_rad"]
    part = burnout & ~success & (fpa >= partial[0] * DEG) & (fpa <= partial[1] * DEG)
    limits = (c["dynamic_pressure_ok"] != 0) & (c["alpha_ok"] != 0) & (c["q_alpha_ok"] != 0)
    within = success & limits
    miss = np.sqrt((c["altitude_miss_m"] / (alt * c["target_altitude_m"])) ** 2
                   + (c["speed_miss_m_s"] / (vel * c["target_speed_m_s"])) ** 2
                   + (c["fpa_miss_rad"] / (fpa_deg * DEG)) ** 2)
    best = int(np.flatnonzero(burnout)[np.argmin(miss[burnout])]) if burnout.any() else None
    lightest = None
    if within.any():
        w = np.flatnonzero(within)
        lightest = int(w[np.argmin(c["glow_kg"][w])])  # first of equal weights
    return dict(successful=np.flatnonzero(success), partial=np.flatnonzero(part),
                within=np.flatnonzero(within), best_miss=best, min_glow=lightest, miss=miss)


def check_filter(p, tol, label):
    """/filter and /top of `p` agree with thesis_filter(**tol) on all rows."""
    c = read_cases(p)
    exp = thesis_filter(c, **tol)
    with h5py.File(p, "r") as f:
        g = f["filter"]
        assert g.attrs["altitude_fraction"] == tol.get("alt", 0.005), label
        assert g.attrs["velocity_fraction"] == tol.get("vel", 0.005), label
        assert abs(g.attrs["flight_path_angle_deg"] - tol.get("fpa_deg", 0.5)) < 1e-12, label
        lo, hi = tol.get("partial", (-2.0, 5.0))
        assert abs(g.attrs["partial_fpa_min_deg"] - lo) < 1e-12 and abs(g.attrs["partial_fpa_max_deg"] - hi) < 1e-12
        assert g.attrs["rows_filtered"] == len(c["case_index"]), label
        for name, key in [("successful_index", "successful"), ("partial_index", "partial"),
                          ("successful_within_limits_index", "within")]:
            got = g[name][:]
            assert np.array_equal(got, exp[key]), f"{label}: /filter/{name} {got[:20]} != {exp[key][:20]}"
        # /filter/successful/<column>: the successful rows of every /cases column.
        assert sorted(g["successful"]) == sorted(c), label
        for k in c:
            got = g["successful"][k][:]
            want = c[k][exp["successful"]].astype(np.float64)
            assert got.tobytes() == want.tobytes(), f"{label}: /filter/successful/{k}"
        # /top: the right rows, re-flown to the same burnout as the sweep's row.
        for name in ["best_miss", "min_glow"]:
            want = exp[name]
            if want is None:
                assert name not in f["top"], f"{label}: /top/{name} present without such a case"
                continue
            t = f["top"][name]
            assert int(t.attrs["case_index"]) == want, f"{label}: /top/{name} case {t.attrs['case_index']} != {want}"
            for k in t["result"]:
                got = t["result"][k][0]
                row = c[k][want]
                assert bits(got) == bits(row) or (np.isnan(got) and np.isnan(row)), \
                    f"{label}: /top/{name}/result/{k} = {got!r}, /cases row {want} has {row!r}"
            assert len(t["time_s"]) > 10, f"{label}: /top/{name} has no history"
    return exp


# ---------------------------------------------------------------------------------------------

def test_threads_identical_and_layout(study):
    t0 = time.time()
    a1, a2 = path("a1.h5"), path("a2.h5")
    r1 = ok("sweep", study, "-o", a1, "--threads", "1")
    ok("sweep", study, "-o", a2, "--threads", "2", "--chunk", "7")
    assert "cases: %d" % N_SMALL in r1.stdout, r1.stdout
    c1, c2 = read_cases(a1), read_cases(a2)
    same_cases(c1, c2, "--threads 1 vs --threads 2")
    with h5py.File(a1, "r") as f1, h5py.File(a2, "r") as f2:
        assert f1.attrs["creator"] == "THEO" and f1.attrs["file_kind"] == "sweep"
        assert int(f1.attrs["case_count"]) == N_SMALL and int(f1.attrs["completed"]) == 1
        assert int(f1.attrs["threads"]) == 1 and int(f2.attrs["threads"]) == 2
        assert sorted(f1["grid"]) == sorted(f2["grid"]) == sorted(AXES)
        for k in f1["grid"]:
            assert f1["grid"][k][:].tobytes() == f2["grid"][k][:].tobytes(), k
        assert f1["grid"].attrs["axis_order"].split("\n") == AXES
        for k in f1["cases"]:
            d = f1["cases"][k]
            for attr in ["units", "description"]:
                v = d.attrs.get(attr)
                assert isinstance(v, str) and (v != "" or attr == "units"), f"/cases/{k}: attribute {attr} = {v!r}"
            assert d.attrs["description"].strip(), k
            assert d.shape == (N_SMALL,), (k, d.shape)
            assert d.compression == "gzip" and d.shuffle, f"/cases/{k}: filters {d.compression} {d.shuffle}"
        assert f1["cases/pitch.primary.rate_deg_s"].attrs["units"] == "deg/s"
        assert f1["cases/vehicle.payload_mass_kg"].attrs["units"] == "kg"
    # Grid and axis columns: the decimals' doubles, first axis outermost.
    values = [[float(x) for x in PAYLOAD], [float(x) for x in LENGTH], [float(x) for x in RATE],
              [float(x) for x in SECONDARY]]
    with h5py.File(a1, "r") as f:
        for name, v in zip(AXES, values):
            assert f["grid"][name][:].tobytes() == np.array(v).tobytes(), f"/grid/{name} = {f['grid'][name][:]}"
    mesh = np.meshgrid(*[np.array(v) for v in values], indexing="ij")
    for name, m in zip(AXES, mesh):
        assert c1[name].tobytes() == m.ravel().tobytes(), f"/cases/{name} is not the grid product"
    assert np.array_equal(c1["case_index"], np.arange(N_SMALL)) and c1["case_index"].dtype == np.int64
    # The target class recorded per row agrees with the thesis rule at the study tolerances.
    exp = thesis_filter(c1)
    assert np.array_equal(np.flatnonzero(c1["target_class"] == 2), exp["successful"])
    assert np.array_equal(np.flatnonzero(c1["target_class"] == 1), exp["partial"])
    # h5dump reads the file; -p shows the filters.
    r = subprocess.run(["h5dump", "-H", a1], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and "/cases" not in r.stderr, r.stderr
    assert 'GROUP "cases"' in r.stdout and 'DATASET "case_index"' in r.stdout
    r = subprocess.run(["h5dump", "-H", "-p", "-d", "/cases/altitude_m", a1], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert "SHUFFLE" in r.stdout and "DEFLATE" in r.stdout, r.stdout
    print(f"(a) threads identical, layout ok: {time.time() - t0:.1f} s")
    return a1, c1


def fly_json(*args):
    return json.loads(ok("fly", *args, "--json").stdout)


def test_fly_rows(study, a1, c1):
    t0 = time.time()
    exp = thesis_filter(c1)
    rng = random.Random(7)
    sample = sorted(set(rng.sample(range(N_SMALL), 5)) | {0, N_SMALL - 1} | set(exp["successful"][:2].tolist()))
    result_keys = None
    for n in sample:
        a = fly_json("--from", a1, "--case", str(n))
        b = fly_json(study, "--case", str(n))
        assert a == b, f"case {n}: fly --from and fly STUDY differ"
        keys = [k for k in a if k not in ("study", "status_name", "target_class_name")]
        result_keys = keys
        for k in keys:
            row = c1[k][n]
            v = a[k]
            if v is None:
                assert np.issubdtype(c1[k].dtype, np.floating) and not np.isfinite(row), f"case {n} {k}: null vs {row!r}"
            elif np.issubdtype(c1[k].dtype, np.floating):
                assert bits(v) == bits(row), f"case {n} {k}: fly {v!r} vs row {row!r}"
            else:
                assert float(v) == float(int(v)) and int(v) == int(row), f"case {n} {k}: fly {v!r} vs row {row!r}"
        assert a["status_name"] == ("burnout" if c1["status"][n] == 0 else a["status_name"])
    # Out-of-range case: refused with the grid size.
    refused(["fly", "--from", a1, "--case", str(N_SMALL)], f"the grid has {N_SMALL} cases")
    print(f"(b) {len(sample)} rows equal theo fly --case: {time.time() - t0:.1f} s")
    return result_keys


def test_filter(a1):
    t0 = time.time()
    exp = check_filter(a1, {}, "theo sweep")
    # The study is not degenerate: successes exist, some violate the q*alpha limit, and the
    # lightest success is not the lightest within limits.
    c = read_cases(a1)
    assert len(exp["successful"]) >= 3, exp["successful"]
    assert 0 < len(exp["within"]) < len(exp["successful"]), (exp["within"], exp["successful"])
    assert exp["min_glow"] is not None and exp["best_miss"] is not None
    assert c["glow_kg"][exp["min_glow"]] > c["glow_kg"][exp["successful"]].min()
    assert len(exp["partial"]) > 0
    # normalized_miss column equals the computed one.
    burn = c["status"] == 0
    assert np.allclose(c["normalized_miss"][burn], exp["miss"][burn], rtol=1e-12, atol=0)

    r = ok("filter", a1, "--altitude-tol", "0.01", "--velocity-tol", "0.01")
    loose = check_filter(a1, dict(alt=0.01, vel=0.01), "filter --altitude-tol 0.01 --velocity-tol 0.01")
    assert len(loose["successful"]) > len(exp["successful"])
    assert set(exp["successful"]) <= set(loose["successful"])
    assert f"successful: {len(loose['successful'])}" in r.stdout, r.stdout

    ok("filter", a1, "--fpa-tol-deg", "0.05", "--partial-fpa", "-1:3")
    tight = check_filter(a1, dict(fpa_deg=0.05, partial=(-1.0, 3.0)), "filter --fpa-tol-deg 0.05 --partial-fpa -1:3")
    assert len(tight["successful"]) < len(exp["successful"]) or len(exp["successful"]) == 0

    ok("filter", a1, "--altitude-tol", "0.0001")  # nothing successful: /top/min_glow absent
    none = check_filter(a1, dict(alt=0.0001), "filter --altitude-tol 0.0001")
    assert none["min_glow"] is None

    refused(["filter", a1, "--altitude-tol", "1.5"], "--altitude-tol: value 1.5", "must be in (0, 1)")
    # The same ranges as the study's [tolerances]: -1 is no "unset" sentinel, 90 deg is allowed.
    refused(["filter", a1, "--velocity-tol", "-1"], "--velocity-tol: value -1", "must be in (0, 1)")
    refused(["filter", a1, "--fpa-tol-deg", "90.5"], "--fpa-tol-deg: value 90.5", "must be in (0, 90]")
    ok("filter", a1, "--fpa-tol-deg", "90")
    check_filter(a1, dict(fpa_deg=90.0), "filter --fpa-tol-deg 90")
    refused(["filter", a1, "--partial-fpa", "5:1"], "--partial-fpa", "MIN:MAX")
    ok("filter", a1)  # back to the study's tolerances
    check_filter(a1, {}, "theo filter (defaults)")
    print(f"(c) filter and top cases: {time.time() - t0:.1f} s")


def start_sweep(args):
    return subprocess.Popen([THEO, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def test_swmr_and_reference():
    """The uninterrupted reference run of the big grid, watched by an h5py SWMR reader."""
    t0 = time.time()
    ref = path("big_ref.h5")
    proc = start_sweep(big_args(ref, "--threads", "2"))
    # The reader watches until it has seen three row counts (or the sweep ends) and may keep the
    # file open past the end: the finished sweep's bookkeeping opens the file beside its readers.
    snapshots, last, errors = [], 0, []
    while proc.poll() is None and len(snapshots) < 3:
        try:
            with h5py.File(ref, "r", libver="latest", swmr=True) as f:
                ci_d, alt_d = f["cases/case_index"], f["cases/altitude_m"]
                while proc.poll() is None and len(snapshots) < 3:
                    ci_d.refresh()
                    ci = ci_d[:]
                    alt_d.refresh()  # written before case_index: at least as long
                    n = len(ci)
                    assert n >= last, f"SWMR reader: row count went from {last} to {n}"
                    last = n
                    assert np.array_equal(ci, np.arange(n)), f"SWMR reader: case_index != 0..{n - 1}: {ci[:5]}..."
                    alt = alt_d[:n]
                    assert len(alt) == n, f"SWMR reader: altitude_m has {len(alt)} < {n} rows"
                    assert not np.isnan(alt).any(), f"SWMR reader: NaN altitude in committed rows {np.flatnonzero(np.isnan(alt))[:5]}"
                    if n and (not snapshots or snapshots[-1][0] != n):
                        snapshots.append((n, alt.copy()))
                    time.sleep(0.05)
        except (OSError, KeyError) as e:  # not created yet / not yet in SWMR mode
            errors.append(repr(e))
            time.sleep(0.05)
    out, err = proc.communicate(timeout=300)
    assert proc.returncode == 0, f"reference sweep: exit {proc.returncode}\n{out}\n{err}"
    c = read_cases(ref)
    assert len(c["case_index"]) == N_BIG
    assert not np.isnan(c["altitude_m"]).any()
    # Every snapshot was a prefix of the final data; the reader saw the file grow.
    for n, alt in snapshots:
        assert alt.tobytes() == c["altitude_m"][:n].tobytes(), f"SWMR snapshot of {n} rows differs from the final file"
    assert len(snapshots) >= 2, f"SWMR reader saw only {[n for n, _ in snapshots]} rows (errors: {errors[-3:]})"
    assert snapshots[0][0] < N_BIG
    print(f"(e) SWMR reader: row counts {[n for n, _ in snapshots]}; reference run {time.time() - t0:.1f} s")
    return ref, c


def test_kill_and_resume(ref_cases, seed):
    """SIGKILL at random moments (the first soon after start), --resume after each, until done."""
    t0 = time.time()
    rng = random.Random(seed)
    out = path("big_killed.h5")
    history = []
    for attempt in range(5):
        resume = ["--resume"] if attempt > 0 else []
        proc = start_sweep(big_args(out, "--threads", "2", *resume))
        delay = rng.uniform(0.3, 0.6) if attempt == 0 else rng.uniform(0.3, 3.0)
        try:
            proc.wait(timeout=delay)
        except subprocess.TimeoutExpired:
            proc.send_signal(signal.SIGKILL)
        o, e = proc.communicate(timeout=60)
        if proc.returncode == 0:
            history.append(f"finished before the kill at {delay:.2f} s")
            break
        assert proc.returncode == -signal.SIGKILL, f"sweep exit {proc.returncode}\n{o}\n{e}"
        assert os.path.exists(out), f"killed after {delay:.2f} s: no output file\n{o}\n{e}"
        history.append(f"killed at {delay:.2f} s with {committed_rows(out)} rows")
    else:
        r = ok(*big_args(out, "--threads", "2", "--resume"))
        history.append("resumed to completion")
    c = read_cases(out)
    same_cases(c, ref_cases, f"resumed after {history}")
    with h5py.File(out, "r") as f:
        assert int(f.attrs["completed"]) == 1 and "filter" in f and "top" in f
    # A completed file is not resumed again.
    refused(big_args(out, "--resume"), out, "already complete")
    print(f"(d) kill -9 / resume {history}: {time.time() - t0:.1f} s")


def test_sigint(ref_cases, seed):
    """SIGINT: a clean interrupt, exit 130, a resume hint, every committed row valid, resumable."""
    t0 = time.time()
    rng = random.Random(seed + 1)
    out = path("big_sigint.h5")
    # One thread (~1.8 s for this grid on the 2-core VM, bench/README.md round 6656a11). The
    # interrupt comes once a first 256-case chunk (~25 ms) is committed, as a reader sees it (a
    # fixed delay could land before the start-up ends on a loaded machine), plus up to 0.3 s: the
    # run must still be going then.
    proc = start_sweep(big_args(out, "--threads", "1"))
    wait_for_rows(proc, out, 1)
    time.sleep(rng.uniform(0.0, 0.3))
    assert proc.poll() is None, "the sweep ended before the interrupt: grid too small for this machine"
    proc.send_signal(signal.SIGINT)
    o, e = proc.communicate(timeout=120)
    assert proc.returncode == 130, f"SIGINT: exit {proc.returncode}\n{o}\n{e}"
    assert "interrupted after" in o and "--resume" in o and out in o, o
    done = int(o.split("interrupted after ")[1].split()[0])
    assert 0 < done < N_BIG, o
    with h5py.File(out, "r") as f:
        assert int(f.attrs["completed"]) == 0
        ci = f["cases/case_index"][:]
        assert np.array_equal(ci, np.arange(done)), f"after SIGINT: case_index has {len(ci)} rows, message says {done}"
        for k in f["cases"]:
            assert f["cases"][k][:done].tobytes() == ref_cases[k][:done].tobytes(), k
        assert "filter" not in f
    r = ok(*big_args(out, "--threads", "1", "--resume"))  # (thread count may differ on resume)
    assert f"resuming after {done} committed cases" in r.stdout, r.stdout
    same_cases(read_cases(out), ref_cases, f"resumed after SIGINT at {done} rows")
    print(f"(d) SIGINT after {done} rows, exit 130, resumed: {time.time() - t0:.1f} s")


def test_refusals(study, a1, result_keys):
    t0 = time.time()
    # Existing output without --resume or --overwrite; the file is untouched.
    before = open(a1, "rb").read()
    refused(["sweep", study, "-o", a1], a1, "exists", "--resume", "--overwrite")
    assert open(a1, "rb").read() == before
    # --resume on a complete file of another grid / study.
    refused(["sweep", study, "-o", a1, "--resume", "--set", "sweep.axes.pitch_rate_deg_s={values=[-0.4]}"],
            a1, "--resume", "another study or grid", "cli_sweep_small")
    refused(["sweep", TABLE_2_4, "-o", a1, "--resume"], a1, "another study or grid")
    assert open(a1, "rb").read() == before, "a refused --resume changed the file"
    # --resume on an HDF5 file that is not THEO's, a text file, a missing file.
    other = path("other.h5")
    with h5py.File(other, "w") as f:
        f["x"] = np.arange(10)
        f.attrs["creator"] = "someone else"
    other_bytes = open(other, "rb").read()
    refused(["sweep", study, "-o", other, "--resume"], other, "not a THEO sweep file")
    assert open(other, "rb").read() == other_bytes, "a refused --resume changed a foreign HDF5 file"
    text = path("notes.h5")
    with open(text, "w") as f:
        f.write("not an HDF5 file\n" * 10)
    r = refused(["sweep", study, "-o", text, "--resume"], text)
    assert open(text).read() == "not an HDF5 file\n" * 10
    assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) <= 3, r.stderr
    missing = path("missing.h5")
    refused(["sweep", study, "-o", missing, "--resume"], missing, "no such file")
    assert not os.path.exists(missing)
    refused(["sweep", study, "-o", path("x.h5"), "--resume", "--overwrite"], "exclude")
    # filter/export/fly --from on a file that is not a sweep file.
    refused(["filter", other], other, "not a THEO sweep file")
    refused(["export", other, "--csv", path("o.csv")], other, "not a THEO sweep or optimization file")
    refused(["fly", "--from", other, "--case", "0"], other, "not a THEO sweep or optimization file")
    # Grid above case_limit: refused without --yes (no file written), accepted with it.
    limited = path("limited.h5")
    refused(["sweep", study, "-o", limited, "--set", "sweep.case_limit=100"],
            f"{N_SMALL} cases exceed sweep.case_limit = 100", "--yes")
    assert not os.path.exists(limited)
    ok("sweep", study, "-o", limited, "--set", "sweep.case_limit=100", "--yes")
    assert len(read_cases(limited)["case_index"]) == N_SMALL
    # --overwrite replaces.
    ok("sweep", study, "-o", limited, "--overwrite", "--set", "sweep.axes.pitch_rate_deg_s={values=[-0.4]}")
    assert len(read_cases(limited)["case_index"]) == N_SMALL // len(RATE)

    # CSV export: header = /cases columns in file order (axes, result columns, case_index); every
    # value reads back as the row's double; --successful = the /filter/successful_index rows.
    c = read_cases(a1)
    with h5py.File(a1, "r") as f:
        succ = f["filter/successful_index"][:]
    header = AXES + result_keys + ["case_index"]
    for flag, rows in [([], np.arange(N_SMALL)), (["--successful"], succ)]:
        out = path("export%s.csv" % ("_s" if flag else ""))
        r = ok("export", a1, "--csv", out, *flag)
        assert f"wrote {len(rows)} rows" in r.stdout, r.stdout
        with open(out, newline="") as fh:
            table = list(csv.reader(fh))
        assert table[0] == header, f"CSV header {table[0]}"
        assert len(table) == 1 + len(rows), (len(table), len(rows))
        for line, i in zip(table[1:], rows):
            assert len(line) == len(header)
            for text_v, k in zip(line, header):
                v, row = float(text_v), float(c[k][i])
                assert bits(v) == bits(row) or (math.isnan(v) and math.isnan(row)), f"CSV row {i} {k}: {text_v} vs {row!r}"
    print(f"(f) refusals and export: {time.time() - t0:.1f} s")


def main():
    seed = int(os.environ.get("THEO_TEST_SEED", str(int(time.time() * 1000) % 1000000)))
    print(f"THEO_TEST_SEED={seed}  tmp {TMP}")
    t0 = time.time()
    try:
        study = path("small.toml")
        with open(study, "w") as f:
            f.write(SMALL_STUDY)
        a1, c1 = test_threads_identical_and_layout(study)
        keys = test_fly_rows(study, a1, c1)
        test_filter(a1)
        test_refusals(study, a1, keys)
        ref, ref_cases = test_swmr_and_reference()
        test_kill_and_resume(ref_cases, seed)
        test_sigint(ref_cases, seed)
    finally:
        shutil.rmtree(TMP, ignore_errors=True)
    print(f"all sweep CLI checks passed in {time.time() - t0:.1f} s")


if __name__ == "__main__":
    main()
