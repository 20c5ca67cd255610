"""README.md's sample outputs are what the build prints: scripts/readme_samples.py --check runs every
sample's command with this build's theo and fails when a sample differs, run-to-run variations (times,
rates, hosts, how an MPI run's tasks fell to its ranks) left out. Also: docs/study_reference.md is
`theo reference`'s output. Run by ctest under /usr/bin/python3 with THEO_BINARY and THEO_SOURCE_DIR."""
import os
import subprocess
import sys

THEO = os.environ["THEO_BINARY"]
SRC = os.environ["THEO_SOURCE_DIR"]

r = subprocess.run([sys.executable, os.path.join(SRC, "scripts", "readme_samples.py"), THEO, "--check"],
                   capture_output=True, text=True)
print(r.stdout + r.stderr)
assert r.returncode == 0, "README.md drifted from the build: run scripts/readme_samples.py build/theo"

reference = subprocess.run([THEO, "reference"], capture_output=True, text=True, check=True).stdout
with open(os.path.join(SRC, "docs", "study_reference.md")) as f:
    assert f.read() == reference, "docs/study_reference.md drifted: build/theo reference > docs/study_reference.md"
print("docs/study_reference.md is theo reference's output")
