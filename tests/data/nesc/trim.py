#!/usr/bin/python3
"""Regenerates the trimmed NESC check-case reference data of this folder from the originals
(NASA/TM-2015-218675; see README.md here).

Usage: /usr/bin/python3 tests/data/nesc/trim.py ORIGINAL_DIR [--out DIR] [--check]

ORIGINAL_DIR holds the original case folders (Atmos_01_DroppedSphere/Atmos_01_sim_01.csv, ...).
Every Atmos_NN_sim_KK.csv of the cases in CASES is written to DIR (default: this script's folder)
under the same folder and file name, keeping
  - the columns COLUMNS (time and the reference columns of tools/plot/nesc_reference.py's
    QUANTITIES) that the file has, in the file's own order; a name repeated in a header keeps its
    first column (as nesc_reference.read_columns reads it);
  - the rows at the 0.1 s output times 0, 0.1, ..., 30 s (a row's time within TIME_MATCH_S of
    k / 10 s, the tolerance of nesc_reference.at_times), i.e. the 301 times the test compares;
    tools that write every 0.01 s keep every tenth row;
with each value's text copied exactly as in the original (no reformatting). --check writes nothing
and exits 1 if any file in DIR differs from what would be written (or is missing, or is extra)."""
import argparse
import csv
import glob
import io
import os
import sys

CASES = ["Atmos_01_DroppedSphere", "Atmos_06_DroppedSphereEllipsoidalNoWind",
         "Atmos_07_DroppedSphereSteadyWind", "Atmos_09_EastwardCannonball"]
COLUMNS = ["time", "gePosition_ft_X", "gePosition_ft_Y", "gePosition_ft_Z", "altitudeMsl_ft",
           "feVelocity_ft_s_X", "feVelocity_ft_s_Y", "feVelocity_ft_s_Z", "airDensity_slug_ft3",
           "mach", "dynamicPressure_lbf_ft2"]
STEPS = 300           # 30 s at 0.1 s: times k / 10 s, k = 0..300
TIME_MATCH_S = 1e-5   # one tool writes float32 times (0.10000000149011612 for 0.1 s)


def trimmed(path):
    """The trimmed text of one original CSV."""
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r]
    header = rows[0]
    keep = [header.index(name) for name in COLUMNS if name in header]
    keep.sort()
    time = header.index("time")
    by_step = {}
    for r in rows[1:]:
        t = float(r[time])
        k = round(t * 10)
        if 0 <= k <= STEPS and abs(t - k / 10) <= TIME_MATCH_S:
            if k in by_step:
                sys.exit(f"trim.py: {path}: two rows at t = {k / 10} s")
            by_step[k] = r
    if sorted(by_step) != list(range(STEPS + 1)):
        sys.exit(f"trim.py: {path}: {len(by_step)} of the {STEPS + 1} output times found")
    out = io.StringIO()
    for r in [header] + [by_step[k] for k in range(STEPS + 1)]:
        out.write(",".join(r[i] for i in keep) + "\n")
    return out.getvalue()


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("original", help="the original folder (e.g. shared/reference/nesc-check-cases)")
    p.add_argument("--out", default=os.path.dirname(os.path.abspath(__file__)))
    p.add_argument("--check", action="store_true", help="compare with --out instead of writing")
    a = p.parse_args()
    expected = {}
    for case in CASES:
        paths = sorted(glob.glob(os.path.join(a.original, case, "*_sim_*.csv")))
        if not paths:
            sys.exit(f"trim.py: no {case}/*_sim_*.csv in {a.original}")
        for path in paths:
            expected[os.path.join(case, os.path.basename(path))] = trimmed(path)
    if a.check:
        present = {os.path.relpath(q, a.out) for case in CASES
                   for q in glob.glob(os.path.join(a.out, case, "*.csv"))}
        bad = sorted(present - set(expected))
        for name, text in expected.items():
            target = os.path.join(a.out, name)
            if not os.path.isfile(target) or open(target, newline="").read() != text:
                bad.append(name)
        for name in bad:
            print(f"differs: {name}")
        print(f"{len(expected) - len(bad)} of {len(expected)} files as trimmed from {a.original}")
        return 1 if bad else 0
    for name, text in expected.items():
        os.makedirs(os.path.join(a.out, os.path.dirname(name)), exist_ok=True)
        with open(os.path.join(a.out, name), "w", newline="") as f:
            f.write(text)
    print(f"{len(expected)} files written to {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
