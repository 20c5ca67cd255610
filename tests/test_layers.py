"""The layers' dependencies point one way (README "Layout"): engine -> io -> tools/run (the
application layer) -> {tools/mpi, tools/cli}, and inside engine core -> models, integrators, guidance
-> flight -> design -> sweep -> optimize, core -> analysis; inside io files -> study, hdf5 -> results.
Read from every #include of the project's sources: a file may include its own folder and the
folders its layer is allowed to see, nothing else. Run by ctest under /usr/bin/python3 with
THEO_SOURCE_DIR."""
import os
import re
import sys

SRC = os.environ["THEO_SOURCE_DIR"]
ENGINE = ["engine/core", "engine/models", "engine/integrators", "engine/guidance", "engine/flight", "engine/design", "engine/sweep",
          "engine/optimize", "engine/analysis"]
IO = ["io/files", "io/study", "io/hdf5", "io/results"]
# Each folder and what it may include besides itself.
ALLOWED = {
    "engine/core": [],
    "engine/models": ["engine/core"],
    "engine/integrators": ["engine/core"],
    "engine/guidance": ["engine/core"],
    "engine/flight": ["engine/core", "engine/models", "engine/integrators", "engine/guidance"],
    "engine/design": ["engine/core", "engine/models", "engine/integrators", "engine/guidance", "engine/flight"],
    "engine/sweep": ["engine/core", "engine/models", "engine/integrators", "engine/guidance", "engine/flight",
                     "engine/design"],
    "engine/optimize": ["engine/core", "engine/models", "engine/integrators", "engine/guidance", "engine/flight",
                        "engine/design", "engine/sweep"],
    "engine/analysis": ["engine/core"],
    "io/files": ENGINE,
    "io/study": ENGINE + ["io/files"],
    "io/hdf5": ["engine/core"],
    "io/results": ENGINE + ["io/files", "io/study", "io/hdf5", "theo"],
    "tools/run": ENGINE + IO,
    "tools/mpi": ["engine/core", "tools/run"],
    "tools/cli": ENGINE + IO + ["tools/run", "theo"],
}

violations, files = [], 0
for folder, allowed in ALLOWED.items():
    for name in sorted(os.listdir(os.path.join(SRC, folder))):
        if not name.endswith((".cpp", ".hpp")):
            continue
        files += 1
        with open(os.path.join(SRC, folder, name)) as f:
            for line_no, line in enumerate(f, 1):
                m = re.match(r'#include "([^"]+)"', line)
                if not m:
                    continue
                target = os.path.dirname(m.group(1))
                if target != folder and target not in allowed:
                    violations.append(f"{folder}/{name}:{line_no}: includes {m.group(1)} ({folder} may not see {target})")
# No folder of sources outside the layers (a new folder must be given its place here).
for top in ("engine", "io", "tools"):
    for entry in sorted(os.listdir(os.path.join(SRC, top))):
        path = f"{top}/{entry}"
        if os.path.isdir(os.path.join(SRC, path)) and path not in ALLOWED and path != "tools/plot":
            violations.append(f"{path}: a source folder with no place in the layers")
print(f"{files} sources in {len(ALLOWED)} folders")
if violations:
    print("\n".join(violations))
    sys.exit(1)
print("ok: every include points down the layers")
