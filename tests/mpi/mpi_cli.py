"""Helpers shared by the MPI tests (not a test itself): launching ranks and comparing files bit for bit."""
import os
import subprocess

import h5py

THEO = os.environ["THEO_BINARY"]
SRC = os.environ["THEO_SOURCE_DIR"]
MPIEXEC = os.environ["THEO_MPIEXEC"]


def mpirun(n):
    """The launcher prefix for n ranks; the machine has 2 cores, so 3 ranks run --oversubscribe
    (and --allow-run-as-root when root)."""
    extra = ["--allow-run-as-root"] if os.geteuid() == 0 else []
    return [MPIEXEC, "-np", str(n), "--oversubscribe", *extra]


def run(cmd, expect=0, timeout=300):
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    assert r.returncode == expect, f"{' '.join(cmd)}: exit {r.returncode}, expected {expect}\n{r.stdout}\n{r.stderr}"
    return r


def datasets(p):
    """Every dataset of the file: path -> numpy array."""
    out = {}
    with h5py.File(p, "r") as f:
        f.visititems(lambda name, obj: out.__setitem__(name, obj[()]) if isinstance(obj, h5py.Dataset) else None)
    return out


def same_file(got, want, what):
    """Asserts both files hold the same datasets with the same dtype, shape and bytes."""
    a, b = datasets(got), datasets(want)
    assert sorted(a) == sorted(b), f"{what}: datasets differ: {sorted(set(a) ^ set(b))[:10]}"
    for k in a:
        assert a[k].dtype == b[k].dtype and a[k].shape == b[k].shape, \
            f"{what}: {k}: {a[k].dtype}{a[k].shape} vs {b[k].dtype}{b[k].shape}"
        if a[k].dtype == object:  # strings (h5py gives bytes objects): by value
            assert list(a[k]) == list(b[k]), f"{what}: {k} differs"
        elif a[k].tobytes() != b[k].tobytes():  # bitwise: NaN payloads included
            bad = [i for i in range(len(a[k])) if a[k][i:i + 1].tobytes() != b[k][i:i + 1].tobytes()]
            raise AssertionError(f"{what}: {k} differs at rows {bad[:10]} ({len(bad)} rows)")


def rank_pids(proc):
    """MPI rank -> pid of the processes mpirun started on this node."""
    kids = open(f"/proc/{proc.pid}/task/{proc.pid}/children").read().split()
    ranks = {}
    for k in kids:
        try:
            env = open(f"/proc/{k}/environ", "rb").read().split(b"\0")
        except OSError:
            continue
        for e in env:
            if e.startswith(b"OMPI_COMM_WORLD_RANK="):
                ranks[int(e.split(b"=")[1])] = int(k)
    return ranks


def rank_lines(p, ranks):
    """The file's mpi_hosts lines, checked: mpi_ranks == ranks and one line "rank r ..." per rank."""
    with h5py.File(p, "r") as f:
        assert f.attrs["mpi_ranks"] == ranks, f"{p}: mpi_ranks {f.attrs['mpi_ranks']} != {ranks}"
        hosts = f.attrs["mpi_hosts"].splitlines()
    assert len(hosts) == ranks and all(h.startswith(f"rank {r} ") for r, h in enumerate(hosts)), hosts
    return hosts


def rank_values(hosts, key):
    """Each rank's `key=N` from its mpi_hosts line, in rank order."""
    return [int(h.split(f"{key}=")[1].split()[0]) for h in hosts]


def rank_total(hosts, key):
    """The sum over ranks of `key=N` in their mpi_hosts lines."""
    return sum(rank_values(hosts, key))
