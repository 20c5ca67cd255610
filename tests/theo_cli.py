"""Helpers shared by the Python tests (not a test itself: ctest runs tests/test_*.py only)."""
import csv
import os
import subprocess
import tempfile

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
