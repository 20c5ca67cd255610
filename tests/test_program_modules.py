"""`theo` loads what a command needs (tools/cli/program_modules.hpp): `--help`, a single flight
printed as JSON (a study's own or a case of its grid) or written as CSV, `atmosphere` and `budget`
load neither HDF5, NLopt nor Open MPI;
a command on a results file loads the file-commands module (libtheo_files.so) and with it HDF5;
the MPI module only under an MPI launcher (tests/mpi/ run it). Read from the dynamic loader's own
log (LD_DEBUG=libs). Run by ctest under /usr/bin/python3 with THEO_BINARY and THEO_SOURCE_DIR."""
import os
import shutil
import subprocess
import tempfile

THEO = os.environ["THEO_BINARY"]
SRC = os.environ["THEO_SOURCE_DIR"]
VALIDATION = os.path.join(SRC, "studies", "validation", "validation.toml")
BUNDLED = os.path.join(SRC, "studies", "sweeps", "bundled_payload_pitch.toml")
HEAVY = ("libhdf5", "libnlopt", "libmpi", "libtheo_files", "libtheo_mpi", "libcurl")


def loaded(arguments, expect=0):
    """The shared libraries the loader opened running theo with `arguments` (their file names)."""
    env = dict(os.environ, LD_DEBUG="libs")
    r = subprocess.run([THEO] + arguments, capture_output=True, text=True, env=env)
    assert r.returncode == expect, (arguments, r.returncode, r.stdout[-2000:], r.stderr[-2000:])
    names = set()
    for line in r.stderr.splitlines():
        if "calling init:" in line:
            names.add(os.path.basename(line.split("calling init:")[1].strip()))
    assert names, "LD_DEBUG gave no library list"
    return names


tmp = tempfile.mkdtemp(prefix="theo_modules_")
try:
    light = {
        "--help": ["--help"],
        "fly --json": ["fly", VALIDATION, "--json"],
        "fly --case": ["fly", BUNDLED, "--case", "3", "--json"],
        "fly --csv": ["fly", VALIDATION, "--csv", os.path.join(tmp, "h.csv")],
        "atmosphere": ["atmosphere", "--altitude", "0:10000:1000"],
        "budget": ["budget", "--dv", "10300", "--payload", "60000", "--isp", "300,448", "--inert-fraction", "0.06,0.08"],
        "reference": ["reference"],
    }
    for label, arguments in light.items():
        names = loaded(arguments)
        heavy = sorted(n for n in names if n.startswith(HEAVY))
        assert not heavy, f"theo {label} loaded {heavy}"
        print(f"theo {label}: {len(names)} libraries, none of HDF5, NLopt, Open MPI")
    names = loaded(["sweep", BUNDLED, "-o", os.path.join(tmp, "b.h5")])
    assert any(n.startswith("libtheo_files") for n in names) and any(n.startswith("libhdf5") for n in names), names
    assert not any(n.startswith(("libmpi", "libtheo_mpi")) for n in names), names
    names = loaded(["fly", VALIDATION, "-o", os.path.join(tmp, "f.h5")])
    assert any(n.startswith("libhdf5") for n in names), names
    print(f"theo sweep and fly -o: the file-commands module and HDF5, no Open MPI ({len(names)} libraries)")
    print("ok")
finally:
    shutil.rmtree(tmp, ignore_errors=True)
