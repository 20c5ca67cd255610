"""No command may destroy a results file (issue 11). Each check reproduces one finding and
asserts the guarantee of README's "Live and crash-safe" section:

  (a) kill -9 at random instants of a sweep, then --resume until done: /cases bit-identical to an
      uninterrupted run, /filter and /top identical;
  (b) kill -9 at the end of a sweep (0-400 ms after the 100 % line: rows closing, completion copy, re-flown top cases): the file opens, --resume
      completes it (completed = 1 with /filter and /top), export and fly --from work;
  (c) kill -9 during `theo filter`: the file opens and holds the old or the new /filter, never a
      mixture; a filter failing on a damaged chunk leaves the file byte-identical;
  (d) a second writer (sweep --resume, sweep --overwrite, filter) on a running sweep is refused,
      naming the holder; the running sweep is unharmed;
  (e) overwrite rules: every output (fly -o/--csv, export, surface, plot, budget) refuses an
      existing file without --overwrite, never writes a file it reads, keeps the old file through
      a kill -9 of a sweep --overwrite run;
  (f) disk full (a small tmpfs; skipped with a message where mounting is not permitted): fly -o,
      fly --csv, export, filter and sweep exit 2 (no signal), leave no partial output and an
      unchanged input; the sweep resumes to the reference bits once space is free;
  (g) bad input refused with exit 2 before anything is allocated or written.

Run by ctest under /usr/bin/python3 with THEO_BINARY and THEO_SOURCE_DIR set; THEO_TEST_SEED
replays the random kill instants (the seed is printed)."""
import hashlib
import fcntl
import os
import random
import select
import shutil
import signal
import subprocess
import tempfile
import time

import h5py
import numpy as np

THEO = os.environ["THEO_BINARY"]
SRC = os.environ["THEO_SOURCE_DIR"]
VALIDATION = os.path.join(SRC, "studies", "validation", "validation.toml")
TABLE_2_4 = os.path.join(SRC, "studies", "sweeps", "table_2_4_validation.toml")
TMP = tempfile.mkdtemp(prefix="theo_crash_")

# Table 2.4 restricted with --set to 1 x 4 x 27 x 5 x 13 = 7,020 cases (one to three seconds).
SETS = ["sweep.axes.pitch_start_s={values=[8.7]}",
        "sweep.axes.pitch_length_s={values=[4.5,8.5,12.5,15.5]}",
        "sweep.axes.stage1_propellant_kg={values=[700000.0,800000.0,850000.0,900000.0,1000000.0]}"]
N = 1 * 4 * 27 * 5 * 13
# The same slice at pitch start 12.7 s and a tight tolerance, for the tests that must catch a sweep
# while it runs: on one thread it flies for over a second (at the study's tolerance it completes in
# ~0.4 s, and a kill or signal after its completion has nothing to test).
SLOW_SETS = (["sweep.axes.pitch_start_s={values=[12.7]}"] + SETS[1:] +
             ["integrator.relative_tolerance=1e-9", "integrator.relative_tolerance_after_boosters=1e-9"])


def path(name):
    return os.path.join(TMP, name)


def theo(*args, timeout=300):
    return subprocess.run([THEO, *args], capture_output=True, text=True, timeout=timeout)


def expect(rc, args, *needles):
    r = theo(*args)
    assert r.returncode == rc, f"theo {' '.join(args)}: exit {r.returncode}, expected {rc}\n{r.stdout}\n{r.stderr}"
    for n in needles:
        assert n in r.stderr + r.stdout, f"theo {' '.join(args)}: {n!r} not in output:\n{r.stdout}\n{r.stderr}"
    return r


def sweep_args(out, *more, sets=SETS, threads=2):
    a = ["sweep", TABLE_2_4, "-o", out, "--threads", str(threads)]
    for s in sets:
        a += ["--set", s]
    return a + list(more)


def digest(p):
    with open(p, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def read_all(p):
    """/cases, /filter (recursively) and /top results of a file, as bytes per dataset."""
    out = {}
    with h5py.File(p, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset) and (name.startswith(("cases/", "filter/")) or "/result/" in name):
                out[name] = obj[()].tobytes()
        f.visititems(visit)
        out["completed"] = int(f.attrs["completed"])
    return out


def same_results(p, ref, what):
    got = read_all(p)
    assert got["completed"] == 1, f"{what}: not completed"
    assert sorted(got) == sorted(ref), f"{what}: datasets differ: {sorted(set(got) ^ set(ref))[:10]}"
    bad = [k for k in ref if got[k] != ref[k]]
    assert not bad, f"{what}: datasets differ from the reference: {bad[:10]}"


def leftovers(directory):
    return sorted(n for n in os.listdir(directory) if ".theo-writing" in n or ".theo-partial" in n or n.endswith(".lock"))


def start(args, **kw):
    return subprocess.Popen([THEO, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, **kw)


def kill_after(proc, delay):
    try:
        proc.wait(timeout=delay)
        return False
    except subprocess.TimeoutExpired:
        proc.send_signal(signal.SIGKILL)
        proc.communicate(timeout=60)
        return True


def resume_until_done(out, what, sets=SETS):
    r = theo(*sweep_args(out, "--resume", sets=sets))
    assert r.returncode == 0, f"{what}: --resume exit {r.returncode}\n{r.stdout}\n{r.stderr}"
    return r


def test_kill_during_sweep(ref, rng):
    t0 = time.time()
    out = path("killed.h5")
    history = []
    for attempt in range(3):
        proc = start(sweep_args(out, *(["--resume"] if os.path.exists(out) else [])))
        delay = rng.uniform(0.2, 1.5)
        if not kill_after(proc, delay):
            history.append(f"done before {delay:.2f} s")
            break
        history.append(f"killed at {delay:.2f} s")
    else:
        resume_until_done(out, str(history))
    if not os.path.exists(out) or read_all(out)["completed"] != 1:
        resume_until_done(out, str(history))
    same_results(out, ref, f"kill -9 during the sweep {history}")
    assert leftovers(TMP) == [], leftovers(TMP)
    print(f"(a) kill -9 during a sweep {history}, resumed: bit-identical, {time.time() - t0:.1f} s")


def wait_for_output(proc, needle, timeout):
    """Reads the process's stderr until `needle` appears; True if it did."""
    seen = b""
    end = time.time() + timeout
    fd = proc.stderr.fileno()
    while time.time() < end:
        ready, _, _ = select.select([fd], [], [], 0.01)
        if ready:
            chunk = os.read(fd, 65536)
            if not chunk:
                return False
            seen += chunk
            if needle in seen:
                return True
    return False


def test_kill_at_end_of_sweep(ref, rng):
    """The finding: 6 of 10 kills 10-70 ms after the 100 % line left an unopenable, 'already
    complete' file without /filter or /top."""
    t0 = time.time()
    states = []
    for trial in range(4):
        out = path(f"end{trial}.h5")
        proc = start(sweep_args(out))
        assert wait_for_output(proc, b"(100.0%)", 120), "no 100 % progress line"
        delay = rng.uniform(0.0, 0.4)
        time.sleep(delay)
        proc.send_signal(signal.SIGKILL)
        proc.communicate(timeout=60)
        killed = proc.returncode == -signal.SIGKILL
        # Right after the kill the file opens for a reader (plainly once the rows are closed; as a
        # SWMR reader if the writer died while closing them) and completed = 1 implies /filter, /top.
        completed, view = 0, "unreadable until --resume"
        for mode in [dict(), dict(libver="latest", swmr=True)]:
            try:
                with h5py.File(out, "r", **mode) as f:
                    completed = int(f.attrs["completed"])
                    if completed:
                        assert "filter" in f and "top" in f, "completed = 1 without /filter or /top"
                    view = "plain" if not mode else "swmr"
                    break
            except OSError:
                pass
        states.append(f"{delay * 1000:.0f} ms: {'completed' if completed else 'resumable'} ({view})"
                      f"{'' if killed else ' (exited first)'}")
        if not completed:
            r = theo(*sweep_args(out, "--resume"))
            # (The view read right after the kill may lag the completed file: then --resume says
            # so, and same_results below checks the file is complete.)
            assert r.returncode == 0 or "already complete" in r.stderr, \
                f"kill {delay * 1000:.0f} ms after 100 %: --resume exit {r.returncode}: {r.stderr}"
        same_results(out, ref, f"kill {delay * 1000:.0f} ms after the 100 % line")
        expect(0, ["export", out, "--csv", path(f"end{trial}.csv")])
        expect(0, ["fly", "--from", out, "--case", "3", "--json"])
        os.remove(path(f"end{trial}.csv"))
        os.remove(out)
        # A kill after the completed file was renamed into place but before the lock file was
        # removed leaves NAME.lock (README: harmless, not held, replaced by the next writer).
        if os.path.exists(out + ".lock"):
            with open(out + ".lock") as lock:
                fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)  # raises if someone still holds it
            os.remove(out + ".lock")
    assert leftovers(TMP) == [], leftovers(TMP)
    print(f"(b) kill -9 at the end of a sweep: {states}; all completed by --resume, {time.time() - t0:.1f} s")


def test_filter_crash_safe(ref_path, rng):
    t0 = time.time()
    # Reference for --altitude-tol 0.01 from an uninterrupted filter.
    tight_ref = path("filter_ref.h5")
    shutil.copy(ref_path, tight_ref)
    expect(0, ["filter", tight_ref, "--partial-fpa", "-1:1"])
    old, new = read_all(ref_path), read_all(tight_ref)
    assert old["filter/partial_index"] != new["filter/partial_index"], "tolerance changes nothing"
    outcomes = []
    for trial in range(5):
        f = path(f"filter{trial}.h5")
        shutil.copy(ref_path, f)
        proc = start(["filter", f, "--partial-fpa", "-1:1"])
        delay = rng.uniform(0.0, 0.25)
        killed = kill_after(proc, delay)
        got = read_all(f)  # opens without h5clear
        which = "old" if got == old else "new" if got == new else None
        assert which, f"kill -9 of filter at {delay:.3f} s: /filter is neither the old nor the new one"
        outcomes.append(f"{delay * 1000:.0f} ms: {which}{'' if killed else ' (exited first)'}")
        expect(0, ["filter", f, "--partial-fpa", "-1:1"])
        assert read_all(f) == new
        os.remove(f)
    assert leftovers(TMP) == [], leftovers(TMP)
    # A damaged chunk in a column the filter reads: the filter fails (exit 2), the file is untouched.
    damaged = path("damaged.h5")
    shutil.copy(ref_path, damaged)
    with h5py.File(damaged, "r") as fh:
        info = fh["cases/altitude_miss_m"].id.get_chunk_info(0)
    with open(damaged, "r+b") as fh:
        fh.seek(info.byte_offset + 16)
        fh.write(b"\xde\xad\xbe\xef" * 64)
    before = digest(damaged)
    expect(2, ["filter", damaged, "--partial-fpa", "-1:1"], "damaged", "altitude_miss_m")
    assert digest(damaged) == before, "a failed filter changed the file"
    assert leftovers(TMP) == [], leftovers(TMP)
    print(f"(c) kill -9 during filter {outcomes}; damaged chunk: exit 2, file unchanged; {time.time() - t0:.1f} s")


def test_second_writer(rng):
    t0 = time.time()
    # A sweep that runs long enough for three refusals while it flies (SLOW_SETS), against its own
    # reference.
    slow_ref_path = path("slow_reference.h5")
    r = theo(*sweep_args(slow_ref_path, sets=SLOW_SETS))
    assert r.returncode == 0, r.stderr
    ref = read_all(slow_ref_path)
    out = path("running.h5")
    proc = start(sweep_args(out, sets=SLOW_SETS, threads=1))
    lock = out + ".lock"
    end = time.time() + 30
    while not (os.path.exists(out) and os.path.exists(lock)) and time.time() < end:
        time.sleep(0.01)
    time.sleep(0.2)
    assert proc.poll() is None, "the sweep ended before the second writer could try"
    for args in [sweep_args(out, "--resume", sets=SLOW_SETS), sweep_args(out, "--overwrite", sets=SLOW_SETS),
                 ["filter", out]]:
        expect(2, args, "is being written by pid " + str(proc.pid), "theo sweep")
    assert proc.poll() is None, "the running sweep died"
    kill_after(proc, rng.uniform(0.0, 0.5))
    if proc.returncode != 0:
        # A kill that lands after the file was completed (the faster engine can finish inside the
        # window under load) leaves nothing to resume: --resume says so, as after a kill at the end
        # of a sweep (test_kill_at_end_of_sweep), and same_results checks the file is complete.
        r = theo(*sweep_args(out, "--resume", sets=SLOW_SETS))
        assert r.returncode == 0 or "already complete" in r.stderr, \
            f"second-writer test: --resume exit {r.returncode}\n{r.stdout}\n{r.stderr}"
    same_results(out, ref, "sweep that a second writer tried to join")
    assert leftovers(TMP) == [], leftovers(TMP)
    print(f"(d) second writer (--resume, --overwrite, filter) refused naming pid {proc.pid}; {time.time() - t0:.1f} s")


def test_overwrite_rules(ref_path, rng):
    t0 = time.time()
    good = path("good.h5")
    shutil.copy(ref_path, good)
    good_digest = digest(good)
    flight, hist, table = path("flight.h5"), path("flight.csv"), path("export.csv")
    expect(0, ["fly", VALIDATION, "-o", flight, "--csv", hist])
    expect(0, ["export", good, "--csv", table])
    for p, args in [(flight, ["fly", VALIDATION, "-o", flight]),
                    (hist, ["fly", VALIDATION, "--csv", hist]),
                    (table, ["export", good, "--csv", table]),
                    (good, ["fly", VALIDATION, "-o", good]),
                    (good, ["export", good, "--csv", good, "--overwrite"]),
                    (good, ["fly", "--from", good, "--case", "3", "-o", good, "--overwrite"]),
                    (VALIDATION, ["fly", VALIDATION, "--csv", VALIDATION, "--overwrite"]),
                    (table, ["plot", flight, "--csv", table]),
                    (table, ["budget", "--dv", "9000", "--payload", "10000", "--isp", "300,350",
                             "--inert-fraction", "0.1,0.1", "--csv", table])]:
        before = digest(p)
        r = expect(2, args)
        assert "exists: use --overwrite" in r.stderr or "is an input of this command" in r.stderr, r.stderr
        assert digest(p) == before, f"theo {' '.join(args)} changed {p}"
    assert digest(good) == good_digest
    # The temporary file a kill -9 leaves beside its target (no writer holds the target's lock):
    # the refusal names it, the next writer of the target removes it and says so.
    leftover = path("export.theo-writing.csv")
    with open(leftover, "w") as f:
        f.write("case_index,glow_kg\n0,")  # cut short, as a killed writer leaves it
    r = expect(2, ["export", good, "--csv", table])
    assert f"'{leftover}' beside it is an unfinished copy left by an interrupted write" in r.stderr, r.stderr
    assert "the next write of 'export.csv' removes it" in r.stderr, r.stderr
    assert os.path.exists(leftover)
    # With --overwrite each is replaced (the new content is complete: the CSV re-reads).
    r = expect(0, ["export", good, "--csv", table, "--overwrite", "--successful"])
    assert f"theo: removed '{leftover}', an unfinished copy left by an interrupted write of '{table}'" in r.stderr, r.stderr
    assert not os.path.exists(leftover)
    with open(table) as f:
        assert sum(1 for _ in f) == 1 + len(np.frombuffer(read_all(good)["filter/successful_index"], dtype="<i8"))
    expect(0, ["fly", VALIDATION, "-o", flight, "--csv", hist, "--overwrite"])
    # kill -9 of a sweep --overwrite run keeps the old results at the target (SLOW_SETS: still running
    # at the latest kill below).
    proc = start(sweep_args(good, "--overwrite", sets=SLOW_SETS, threads=1))
    killed = kill_after(proc, rng.uniform(0.3, 0.8))
    if killed:
        assert digest(good) == good_digest, "kill -9 of sweep --overwrite changed the old results"
        assert os.path.exists(path("good.theo-partial.h5")), os.listdir(TMP)
        r = theo(*sweep_args(good, "--resume", sets=SLOW_SETS))
        assert r.returncode == 0, r.stderr
    assert not os.path.exists(path("good.theo-partial.h5"))
    with h5py.File(good, "r") as f:
        assert "pitch_start_s=" not in f.attrs["overrides"] or "12.7" in f.attrs["overrides"]
        assert int(f.attrs["completed"]) == 1
        assert float(f["grid/pitch.primary.start_s"][0]) == 12.7
    assert leftovers(TMP) == [], leftovers(TMP)
    print(f"(e) overwrite rules hold for fly, export, plot, budget; sweep --overwrite "
          f"{'killed' if killed else 'finished'} kept the old file; {time.time() - t0:.1f} s")


def mount_tmpfs(mnt, size):
    os.makedirs(mnt, exist_ok=True)
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", mnt], capture_output=True, text=True)
    return r.returncode == 0, r.stderr.strip()


def fill(mnt, leave_bytes):
    """Fills the tmpfs until about `leave_bytes` remain."""
    st = os.statvfs(mnt)
    free = st.f_bavail * st.f_frsize
    filler = os.path.join(mnt, "filler")
    with open(filler, "ab") as f:
        f.write(b"\0" * max(0, free - leave_bytes))
    return filler


def test_disk_full(ref, ref_path):
    t0 = time.time()
    mnt = path("tmpfs")
    ok, why = mount_tmpfs(mnt, "16m")
    if not ok:
        print(f"(f) disk full: SKIPPED, cannot mount a tmpfs here ({why})")
        return
    try:
        results = []
        # fly -o / --csv / export into a full disk.
        filler = fill(mnt, 16 * 1024)
        for args in [["fly", VALIDATION, "-o", os.path.join(mnt, "f.h5")],
                     ["fly", VALIDATION, "--csv", os.path.join(mnt, "f.csv")],
                     ["export", ref_path, "--csv", os.path.join(mnt, "e.csv")]]:
            r = theo(*args)
            assert r.returncode == 2, f"disk full: theo {' '.join(args)}: exit {r.returncode}\n{r.stderr}"
            assert sorted(os.listdir(mnt)) == ["filler"], f"disk full: {args[0]} left {os.listdir(mnt)}"
            results.append(f"{args[0]} {args[2] if args[0] != 'export' else '--csv'}: exit 2")
        os.remove(filler)
        # filter of a file on a disk without room for its copy: exit 2, the file unchanged.
        f = os.path.join(mnt, "r.h5")
        shutil.copy(ref_path, f)
        before = digest(f)
        filler = fill(mnt, os.path.getsize(f) // 2)
        r = theo("filter", f, "--partial-fpa", "-1:1")
        assert r.returncode == 2, f"disk full: filter exit {r.returncode}\n{r.stderr}"
        assert digest(f) == before, "disk full: filter changed the file"
        assert sorted(os.listdir(mnt)) == ["filler", "r.h5"], os.listdir(mnt)
        results.append("filter: exit 2, file unchanged")
        os.remove(filler)
        os.remove(f)
        # A sweep that fills the disk: exit 2; with space again, --resume gives the reference.
        out = os.path.join(mnt, "s.h5")
        filler = fill(mnt, os.path.getsize(ref_path) // 3)
        r = theo(*sweep_args(out))
        assert r.returncode == 2, f"disk full: sweep exit {r.returncode}\n{r.stderr}"
        os.remove(filler)
        resume_until_done(out, "disk full")
        same_results(out, ref, "sweep resumed after a full disk")
        results.append("sweep: exit 2, resumed bit-identical")
        print(f"(f) disk full: {results}; {time.time() - t0:.1f} s")
    finally:
        subprocess.run(["umount", mnt])


def test_bad_input():
    t0 = time.time()
    base = f'[study]\nname = "bad"\nbase = "{VALIDATION}"\n'
    cases = {
        # The finding: "internal error: stoul", exit 1 (fixed in engine/design/design_parameters.cpp).
        "index": (base + '[sweep.axes]\n"pitch.secondary[99999999999999999999].rate_deg_s" = { values = [0.1] }\n',
                  ["sweep"], "pitch.secondary[99999999999999999999]"),
        # The finding: materialized (793 MB, 7 s) before case_limit refused it.
        "huge_axis": (base + '[sweep.axes]\n"vehicle.payload_mass_kg" = { min = 142000, max = 1e308, step = 1e300 }\n',
                      ["sweep"], "at most 1000000 per axis"),
        "payload_zero": (base + '[vehicle]\npayload_mass_kg = 0\n[vehicle.stage2]\ninert_mass_kg = 0\n', ["fly"],
                         "payload_mass_kg"),
        "base_number": ('[study]\nname = "bad"\nbase = 5\n', ["fly"], "study.base: expected the path"),
        "base_missing": ('[study]\nname = "bad"\nbase = "no_such_base.toml"\n', ["fly"], "does not exist"),
        "base_directory": (f'[study]\nname = "bad"\nbase = "{TMP}"\n', ["fly"], "is a directory"),
    }
    for name, (text, cmd, needle) in cases.items():
        study = path(f"bad_{name}.toml")
        with open(study, "w") as f:
            f.write(text)
        args = [cmd[0], study] + (["-o", path(f"bad_{name}.h5")] if cmd[0] == "sweep" else [])
        t = time.time()
        r = expect(2, args, needle)
        assert "internal error" not in r.stderr, r.stderr
        assert time.time() - t < 5, f"{name}: took {time.time() - t:.1f} s to refuse"
        assert not os.path.exists(path(f"bad_{name}.h5"))
    expect(2, ["fly", VALIDATION, "--set", "study.base=x.toml"], "study.base")
    expect(2, ["fly", path("no_such_study.toml")], "does not exist")
    expect(2, ["fly", TMP], "is a directory")
    # A one-row thrust curve: refused, not flown.
    cat = path("catalog")
    shutil.copytree(os.path.join(SRC, "studies", "catalog"), cat)
    with open(os.path.join(cat, "rsrm_thrust.csv"), "w") as f:
        f.write("time_s,vacuum_thrust_n\n0,1000000\n")
    study = path("one_row.toml")
    with open(study, "w") as f:
        f.write(base + f'[catalog]\nboosters = "{cat}/boosters.toml"\nengines = "{cat}/engines.toml"\n')
    expect(2, ["fly", study], "at least two rows")
    # A refused --resume leaves the file as it was (was: 0 bytes -> 195-byte HDF5 file).
    empty = path("empty.h5")
    open(empty, "w").close()
    expect(2, sweep_args(empty, "--resume"), "not an HDF5 file")
    assert os.path.getsize(empty) == 0
    print(f"(g) bad input: {len(cases) + 5} refusals with exit 2 and a precise message; {time.time() - t0:.1f} s")


def test_short_column_and_hint(ref_path):
    t0 = time.time()
    cut = path("cut.h5")
    shutil.copy(ref_path, cut)
    with h5py.File(cut, "r+") as f:
        f["cases/altitude_m"].resize((N - 100,))
    r = expect(2, ["export", cut, "--csv", path("cut.csv")], "altitude_m", "damaged")
    assert not os.path.exists(path("cut.csv"))
    # The resume hint after SIGINT carries the --set overrides it needs, and works as printed.
    out = path("hint.h5")
    proc = start(sweep_args(out, sets=SLOW_SETS, threads=1), text=True)
    end = time.time() + 30
    while not os.path.exists(out + ".lock") and time.time() < end:
        time.sleep(0.01)
    time.sleep(0.3)  # flying (SLOW_SETS: for over a second)
    assert proc.poll() is None, "the sweep ended before the interrupt"
    proc.send_signal(signal.SIGINT)
    o, e = proc.communicate(timeout=60)
    assert proc.returncode == 130, (proc.returncode, o, e)
    hint = o.split("Continue with:\n")[1].strip()
    for s in SLOW_SETS:
        assert s in hint, f"resume hint lacks --set {s}: {hint}"
    r = subprocess.run(hint.replace("theo ", THEO + " ", 1), shell=True, capture_output=True, text=True)
    assert r.returncode == 0, f"the printed resume command failed: {hint}\n{r.stderr}"
    print(f"(g) cut-short column: export exit 2; resume hint with --set works; {time.time() - t0:.1f} s")


def main():
    seed = int(os.environ.get("THEO_TEST_SEED", str(int(time.time() * 1000) % 1000000)))
    print(f"THEO_TEST_SEED={seed}  tmp {TMP}")
    rng = random.Random(seed)
    t0 = time.time()
    try:
        ref_path = path("reference.h5")
        r = theo(*sweep_args(ref_path))
        assert r.returncode == 0, r.stderr
        ref = read_all(ref_path)
        assert len(np.frombuffer(ref["cases/case_index"], dtype="<i8")) == N
        print(f"reference sweep of {N} cases: {time.time() - t0:.1f} s")
        test_bad_input()
        test_short_column_and_hint(ref_path)
        test_overwrite_rules(ref_path, rng)
        test_kill_during_sweep(ref, rng)
        test_kill_at_end_of_sweep(ref, rng)
        test_filter_crash_safe(ref_path, rng)
        test_second_writer(rng)
        test_disk_full(ref, ref_path)
    finally:
        shutil.rmtree(TMP, ignore_errors=True)
    print(f"all crash-safety checks passed in {time.time() - t0:.1f} s")


if __name__ == "__main__":
    main()
