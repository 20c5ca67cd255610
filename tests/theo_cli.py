"""Helpers shared by the Python tests (not a test itself: ctest runs tests/test_*.py only)."""
import csv
import os
import subprocess
import tempfile
import time

import h5py

THEO = os.environ["THEO_BINARY"]
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def run(arguments, expect=0):
    """Runs theo with `arguments`, asserts its exit code, returns stdout + stderr."""
    result = subprocess.run([THEO] + arguments, capture_output=True, text=True)
    assert result.returncode == expect, (result.returncode, result.stdout, result.stderr)
    return result.stdout + result.stderr


def rows(path):
    """CSV rows as dicts, skipping `#` comment lines."""
    with open(path, newline="") as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def check_png(path):
    """Asserts `path` is a PNG of real content (> 20 kB)."""
    with open(path, "rb") as f:
        data = f.read()
    assert data.startswith(PNG_SIGNATURE), f"{path} is not a PNG"
    assert len(data) > 20000, f"{path} is only {len(data)} bytes"


class ScratchDir:
    """A fresh temporary directory for one test script's files (the script removes it)."""

    def __init__(self, prefix):
        self.dir = tempfile.mkdtemp(prefix=prefix)

    def path(self, name):
        return os.path.join(self.dir, name)

    def write(self, name, text):
        """Writes `text` to `name` in the directory (a study file, say); returns its path."""
        p = self.path(name)
        with open(p, "w") as f:
            f.write(text)
        return p


def committed_rows(path):
    """Rows of a sweep file's /cases whose case_index reads 0, 1, 2, ... (the commit marker, written
    last per chunk), as an SWMR reader sees them while the sweep writes."""
    with h5py.File(path, "r", libver="latest", swmr=True) as f:
        ci = f["cases/case_index"][:]
    n = 0
    while n < len(ci) and ci[n] == n:
        n += 1
    return n


def wait_for_rows(proc, path, rows, timeout=120):
    """Waits until the running sweep `proc` has committed at least `rows` rows to `path`."""
    t0 = time.time()
    while time.time() - t0 < timeout:
        assert proc.poll() is None, f"sweep ended before {rows} rows: {proc.communicate()}"
        try:
            if os.path.exists(path) and committed_rows(path) >= rows:
                return
        except (OSError, KeyError):
            pass  # file being created
        time.sleep(0.02)
    raise AssertionError(f"no {rows} rows in {path} after {timeout} s")
