"""`mpirun -np N theo optimize` against the one-process run, bit for bit (h5py), and its interrupts:

  (a) configuration A from its seed sweep (240 cases in 4 blocks, 4 runs) with 2 and 3 ranks of 1
      thread: every dataset (/evaluations, /runs and each run's history, /best) has the same dtype,
      shape and bytes as `theo optimize --threads 2` without MPI; only rank 0 prints; provenance
      records mpi_ranks and one line per rank whose task counts add up. The same with an integer
      variable (2 combinations, each with its seed sweep) on 3 ranks, and with a rank that cannot read
      its study (reported once, the others do its tasks); bad input on rank 0 ends every rank (exit 2).
  (d) ONE run on 3 ranks (the best seed of the seed sweep with SLSQP; the study's seed with AUGLAG,
      3000 trajectories, at 1 and 2 threads per rank): identical to one process, and the gradients'
      finite-difference flights were spread: the ranks' gradient_flights in mpi_hosts add up to the
      file's gradient evaluations, and the ranks without the run flew some of them.
  (b) a rank interrupted on its own (SIGTERM to rank 1 only, during the runs): rank 1 ends with
      exit 130, rank 0 redoes its run whole, and the file is still identical to one process.
  (c) SIGTERM to one process and to every rank during the runs: exit 130, the file is written with
      every unfinished run "interrupted" (termination 5) and every trajectory flown recorded, no
      temporary or lock file left; SIGTERM during the seed sweep: exit 130, no file at all.

Run by ctest under /usr/bin/python3 with THEO_BINARY, THEO_SOURCE_DIR and THEO_MPIEXEC set."""
import os
import signal
import subprocess
import sys
import time

import h5py
import numpy as np

from mpi_cli import SRC, THEO, mpirun, rank_lines, rank_pids, rank_total, rank_values, run, same_file

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from theo_cli import ScratchDir  # noqa: E402  (tests/theo_cli.py, shared with the other Python tests)

STUDY = os.path.join(SRC, "studies", "optimize", "config_a_optimize.toml")
SCRATCH = ScratchDir("theo_optimize_mpi_")
TMP, path, write_study = SCRATCH.dir, SCRATCH.path, SCRATCH.write
INTERRUPTED = 5  # /runs termination code
# Long runs to interrupt: AUGLAG spends its whole budget on configuration A (bench/README.md), about
# 0.5 ms per trajectory and thread here.
LONG_RUNS = ["--set", "optimize.algorithm=auglag"]


def optimize(study, out, *more):
    return ["optimize", study, "-o", out, *more]


def check_provenance(p, ranks):
    hosts = rank_lines(p, ranks)
    with h5py.File(p, "r") as f:
        # The global searches are runs of the file too (one per island and combination).
        runs = rank_total(hosts, "runs") + (rank_total(hosts, "global_searches") if "global_searches=" in hosts[0] else 0)
        assert runs == f["runs/run"].shape[0], f"{p}: {hosts}"
    return hosts


def test_identical(ref):
    t0 = time.time()
    for n in (2, 3):
        out = path(f"a_np{n}.h5")
        r = run(mpirun(n) + [THEO] + optimize(STUDY, out, "--threads", "1"))
        assert f"ranks {n} (MPI)" in r.stdout and f"rank {n - 1} on " in r.stdout, r.stdout
        assert r.stdout.count("optimize study") == 1 and r.stdout.count("optimum (run") == 1, \
            f"only rank 0 prints:\n{r.stdout}"
        same_file(out, ref, f"configuration A, {n} ranks")
        hosts = check_provenance(out, n)
        blocks = rank_total(hosts, "seed_sweep_blocks")
        assert blocks == 4, f"240 seed-sweep cases are 4 blocks of 64, the ranks flew {blocks}: {hosts}"
    integer = write_study("integer.toml", f'[study]\nname = "int"\nbase = "{STUDY}"\n[optimize]\nseeds = 2\n'
                          '[optimize.variables]\n"vehicle.stage2.engine_count" = { values = [2, 3] }\n')
    run([THEO] + optimize(integer, path("int_ref.h5"), "--threads", "2"))
    run(mpirun(3) + [THEO] + optimize(integer, path("int_np3.h5"), "--threads", "1"))
    same_file(path("int_np3.h5"), path("int_ref.h5"), "2 integer combinations, 3 ranks")
    check_provenance(path("int_np3.h5"), 3)
    # A rank that cannot read its study (MPMD: rank 2 gets another command line): rank 0 reports it
    # once, the other ranks do its tasks, the file is complete; the job's exit code says 2.
    out, missing = path("a_rank_failed.h5"), path("no_such_study.toml")
    r = run(mpirun(2) + [THEO] + optimize(STUDY, out, "--threads", "1") + [":", "-np", "1", THEO] +
            optimize(missing, out, "--threads", "1"), expect=2, timeout=120)
    assert r.stderr.count(f"theo: rank 2: error: {missing}") == 1 and "the other ranks do its tasks" in r.stderr, r.stderr
    same_file(out, ref, "configuration A with rank 2 failed")
    # Bad input seen by rank 0 (the output exists): one message, every rank ends with exit 2.
    r = run(mpirun(3) + [THEO] + optimize(STUDY, out), expect=2, timeout=60)
    assert r.stderr.count("theo: error:") == 1 and "exists: use --overwrite" in r.stderr, r.stderr
    print(f"(a) 2 and 3 ranks, 2 combinations on 3 ranks, a failed rank: identical to one process; bad input on "
          f"rank 0 ends every rank: {time.time() - t0:.1f} s")


def test_one_run_spread():
    t0 = time.time()
    local = ["--set", "optimize.global=none"]  # one local run, no global search before it
    cases = [("best seed, SLSQP", ["--top", "1", *local], "1"),
             ("study seed, AUGLAG", ["--study-seed", *LONG_RUNS, *local], "1"),
             ("study seed, AUGLAG, 2 threads per rank", ["--study-seed", *LONG_RUNS, *local], "2")]
    refs = {}
    for label, more, threads in cases:
        key = " ".join(more)
        if key not in refs:
            refs[key] = path(f"one_run_ref_{len(refs)}.h5")
            run([THEO] + optimize(STUDY, refs[key], "--threads", "2", *more))
        out = path(f"one_run_np3_{threads}_{len(refs)}.h5")
        # --spread-min-ms 0: spread every gradient (config A's are far below the 10 ms default).
        r = run(mpirun(3) + [THEO] + optimize(STUDY, out, "--threads", threads, "--spread-min-ms", "0", *more))
        same_file(out, refs[key], f"one run on 3 ranks, {label}")
        hosts = check_provenance(out, 3)
        flights = rank_values(hosts, "gradient_flights")
        with h5py.File(out, "r") as f:
            assert f["runs/run"].shape[0] == 1
            gradient = int(np.sum(f["evaluations/gradient"][:] == 1))
            traj = int(f["runs/trajectories"][0])
        assert sum(flights) == gradient, f"{label}: ranks flew {flights} gradient flights, the file has {gradient}"
        owner = rank_values(hosts, "runs").index(1)
        helpers = [n for k, n in enumerate(flights) if k != owner]
        # A gradient of the 6 variables splits into 3 parts of 2 while both other ranks wait for a
        # task; the followers join after their first message, so they fly somewhat less than a third.
        assert all(n > 0 for n in helpers), f"{label}: the ranks without the run flew none: {hosts}"
        if traj > 1000:
            assert all(n > gradient / 6 for n in helpers), f"{label}: little spread over the ranks: {hosts}"
        assert f"gradient flights {flights[1]}" in r.stdout, r.stdout
        print(f"(d) one run on 3 ranks ({label}): identical, {traj} trajectories, gradient flights per rank {flights}")
    # A threshold no gradient reaches: the owner flies every batch alone, without a round trip, and
    # the file is the same; the counts (kept batches reported to rank 0) still add up.
    out = path("one_run_np3_kept.h5")
    run(mpirun(3) + [THEO] + optimize(STUDY, out, "--threads", "1", "--spread-min-ms", "1e6", "--study-seed", *LONG_RUNS,
                                    *local))
    same_file(out, refs[" ".join(["--study-seed", *LONG_RUNS, *local])], "one run on 3 ranks, nothing spread")
    flights = rank_values(check_provenance(out, 3), "gradient_flights")
    with h5py.File(out, "r") as f:
        gradient = int(np.sum(f["evaluations/gradient"][:] == 1))
    assert sum(flights) == gradient and sorted(flights)[:2] == [0, 0], f"nothing spread: {flights}, {gradient}"
    print(f"(d) one run on 3 ranks, nothing spread: identical, gradient flights per rank {flights}")
    print(f"(d) {time.time() - t0:.1f} s")


def start(cmd):
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def wait_for_line(proc, text, timeout=60):
    """Reads the command's stdout until a line contains `text` (rank 0 flushes it)."""
    t0 = time.time()
    for line in proc.stdout:
        if text in line:
            return
        assert time.time() - t0 < timeout, f"no '{text}' after {timeout} s"
    raise AssertionError(f"ended before printing '{text}': {proc.communicate()}")


def leftovers():
    return [f for f in os.listdir(TMP) if ".theo-writing" in f or f.endswith(".lock")]


def test_rank_interrupted_alone():
    t0 = time.time()
    ref, out = path("long_ref.h5"), path("long_np2_rank1_term.h5")
    run([THEO] + optimize(STUDY, ref, "--threads", "2", *LONG_RUNS))
    proc = start(mpirun(2) + [THEO] + optimize(STUDY, out, "--threads", "1", *LONG_RUNS))
    wait_for_line(proc, "optimizing 4 seed(s)")
    time.sleep(0.3)  # inside rank 1's first run (each takes ~1.5 s on one thread)
    pids = rank_pids(proc)
    assert sorted(pids) == [0, 1], f"ranks found: {pids}"
    os.kill(pids[1], signal.SIGTERM)
    o, e = proc.communicate(timeout=120)
    assert proc.returncode != 0, f"mpirun exit 0 although rank 1 was interrupted\n{o}\n{e}"
    same_file(out, ref, "rank 1 interrupted alone, its run redone by rank 0")
    assert "Exit code:    130" in e, f"mpirun does not report rank 1's exit 130\n{e}"
    hosts = check_provenance(out, 2)
    print(f"(b) SIGTERM to rank 1 alone: rank 0 redid its run, file identical ({hosts[1]}): {time.time() - t0:.1f} s")


def terminate(proc, prefix):
    """SIGTERM as a batch scheduler sends it: to every rank (srun starts the ranks itself, so each
    gets it directly). mpirun signalled itself passes SIGTERM on 1 s later and SIGKILLs the ranks 1 s
    after that (Open MPI's odls_base_sigkill_timeout): too short a notice on a loaded machine to
    write thousands of trajectories, so that case is documented in README rather than tested."""
    if not prefix:
        proc.send_signal(signal.SIGTERM)
        return
    pids = rank_pids(proc)
    assert sorted(pids) == [0, 1], f"ranks found: {pids}"
    for pid in pids.values():
        os.kill(pid, signal.SIGTERM)


def check_exit(proc, prefix, label, o, e):
    assert proc.returncode == 130, f"{label}: exit {proc.returncode}, expected 130\n{o}\n{e}"


def check_interrupted_file(out, stdout):
    assert "interrupted: runs that had not finished" in stdout, stdout
    with h5py.File(out, "r") as f:
        term, traj = f["runs/termination"][:], f["runs/trajectories"][:]
        assert np.any(term == INTERRUPTED), term
        for r in range(len(term)):
            g = f[f"runs/run_{r}"]
            if term[r] == INTERRUPTED:
                assert g.attrs["termination"] == "interrupted" and "interrupted" in g.attrs["message"]
            else:
                assert g.attrs["termination"] == "evaluation_limit", g.attrs["termination"]
        ev = f["evaluations/run"][:]
        assert len(ev) == f.attrs["trajectories"] == 240 + int(traj.sum())
        for r in range(len(term)):
            assert np.sum(ev == r) == traj[r]
    assert not leftovers(), leftovers()


def test_interrupts():
    t0 = time.time()
    long_budget = LONG_RUNS + ["--set", "optimize.max_evaluations=30000", "--set", "optimize.global=none"]
    for label, prefix in (("one process", []), ("mpirun -np 2", mpirun(2))):
        out = path(f"interrupted_{len(prefix)}.h5")
        proc = start(prefix + [THEO] + optimize(STUDY, out, "--threads", "1", *long_budget))
        wait_for_line(proc, "optimizing 4 seed(s)")
        time.sleep(0.5)
        terminate(proc, prefix)
        o, e = proc.communicate(timeout=60)
        check_exit(proc, prefix, label, o, e)
        check_interrupted_file(out, o)
    big = write_study("big_seed_sweep.toml", f'[study]\nname = "big"\nbase = "{STUDY}"\n[optimize.seed_sweep]\n'
                      '"vehicle.stage1.propellant_mass_kg" = { min = 1.0e6, max = 1.6e6, step = 1.0e3 }\n')
    for label, prefix in (("one process", []), ("mpirun -np 2", mpirun(2))):
        out = path(f"seed_sweep_interrupted_{len(prefix)}.h5")
        proc = start(prefix + [THEO] + optimize(big, out, "--threads", "1"))
        wait_for_line(proc, "cases: 36060")
        time.sleep(0.5)
        terminate(proc, prefix)
        o, e = proc.communicate(timeout=60)
        check_exit(proc, prefix, f"seed sweep, {label}", o, e)
        assert "interrupted during the seed sweep" in o and "nothing written" in o, o
        assert not os.path.exists(out) and not leftovers(), (out, leftovers())
    print(f"(c) SIGTERM during the runs (file with interrupted runs) and the seed sweep (no file), "
          f"with and without MPI: {time.time() - t0:.1f} s")


if __name__ == "__main__":
    t0 = time.time()
    ref = path("a_ref.h5")
    run([THEO] + optimize(STUDY, ref, "--threads", "2"))
    test_identical(ref)
    test_one_run_spread()
    test_rank_interrupted_alone()
    test_interrupts()
    print(f"MPI optimize tests passed in {time.time() - t0:.1f} s")
    sys.exit(0)
