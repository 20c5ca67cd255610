"""Seeded fuzzer over study files and CSV tables: every mutated input must give exit 0 (valid) or
exit 2 (refused with a message) -- never a signal, an exit 1 ("internal error"), a hang, or a
changed input file.

Each case copies the validation study with its catalog and tables into a scratch tree, applies one
to three mutations to one file (study TOML, catalog TOML, thrust curve or drag table CSV), and runs
`theo fly` (with -o and --csv into the tree) or, for every fourth case, a tiny `theo sweep`.

CI runs THEO_FUZZ_CASES (default 200) cases; the nightly mode sets it higher (README, "Live and
crash-safe"). THEO_TEST_SEED replays a run (the seed is printed; each failure names its case).
Run by ctest under /usr/bin/python3 with THEO_BINARY and THEO_SOURCE_DIR set."""
import hashlib
import os
import random
import shutil
import subprocess
import sys
import tempfile
import time

THEO = os.environ["THEO_BINARY"]
SRC = os.environ["THEO_SOURCE_DIR"]
CASES = int(os.environ.get("THEO_FUZZ_CASES", "200"))
TIMEOUT_S = 60  # a valid fly takes well under a second; a hang is a failure

# Numbers that stress parsers and physics: zero, signs, extremes, non-finite, huge integers.
NASTY_NUMBERS = ["0", "-0", "-1", "1e308", "-1e308", "1e-320", "nan", "inf", "-inf", "1e300",
                 "99999999999999999999", "-99999999999999999999", "18446744073709551616",
                 "4294967296", "0.5", "1", "2", "1e9", "3.4e38", "\"text\"", "[]", "{}", "true"]
NASTY_WORDS = ["", "=", "[", "]", "[[x]]", "\"", "'", "#", ",", "\x00", "\xff", "é", "..", "/",
               "a.b.c = 1", "[vehicle]", "[study]\nbase = 5", "[sweep.axes]", "nan,nan", ",,,",
               "time_s,vacuum_thrust_n", "1,2,3,4,5"]


def tree_hashes(root):
    out = {}
    for d, _, files in os.walk(root):
        for f in files:
            p = os.path.join(d, f)
            with open(p, "rb") as fh:
                out[os.path.relpath(p, root)] = hashlib.sha256(fh.read()).hexdigest()
    return out


def mutate_text(text, rng):
    lines = text.split("\n")
    kind = rng.randrange(8)
    i = rng.randrange(len(lines)) if lines else 0
    if kind == 0 and lines:  # drop a line
        del lines[i]
    elif kind == 1 and lines:  # duplicate a line
        lines.insert(i, lines[i])
    elif kind == 2 and lines:  # replace a number in a line
        line = lines[i]
        digits = [k for k, c in enumerate(line) if c.isdigit()]
        if digits:
            k = rng.choice(digits)
            a = k
            while a > 0 and (line[a - 1].isdigit() or line[a - 1] in ".eE+-"):
                a -= 1
            b = k
            while b < len(line) and (line[b].isdigit() or line[b] in ".eE+-"):
                b += 1
            lines[i] = line[:a] + rng.choice(NASTY_NUMBERS) + line[b:]
    elif kind == 3 and lines:  # replace a value after '='
        line = lines[i]
        if "=" in line:
            lines[i] = line[:line.index("=") + 1] + " " + rng.choice(NASTY_NUMBERS)
    elif kind == 4:  # insert a nasty word
        lines.insert(i, rng.choice(NASTY_WORDS))
    elif kind == 5:  # truncate at a random byte
        joined = "\n".join(lines)
        return joined[:rng.randrange(len(joined) + 1)]
    elif kind == 6 and len(lines) > 1:  # swap two lines
        j = rng.randrange(len(lines))
        lines[i], lines[j] = lines[j], lines[i]
    else:  # flip one character
        joined = "\n".join(lines)
        if joined:
            k = rng.randrange(len(joined))
            joined = joined[:k] + chr(rng.choice([0x20, 0x22, 0x2C, 0x2E, 0x3D, 0x5B, 0x5D, 0x30 + rng.randrange(10)])) + joined[k + 1:]
        return joined
    return "\n".join(lines)


SWEEP_TABLE = """
[sweep]
case_limit = 50

[sweep.axes]
"vehicle.payload_mass_kg" = { values = [143000.0, 145000.0] }
pitch_rate_deg_s = { min = -0.40, max = -0.42, step = -0.01 }
"""


def one_case(case, rng, pristine, scratch):
    tree = os.path.join(scratch, f"case{case}")
    shutil.copytree(pristine, tree)
    study = os.path.join(tree, "validation", "validation.toml")
    sweep = case % 4 == 3
    if sweep:
        with open(study, "a") as f:
            f.write(SWEEP_TABLE)
    targets = [study, study, os.path.join(tree, "validation", "drag_cd_vs_mach.csv"),
               os.path.join(tree, "catalog", "rsrm_thrust.csv"), os.path.join(tree, "catalog", "boosters.toml"),
               os.path.join(tree, "catalog", "engines.toml")]
    target = rng.choice(targets)
    with open(target, encoding="utf-8", errors="surrogateescape") as f:
        text = f.read()
    for _ in range(rng.randint(1, 3)):
        text = mutate_text(text, rng)
    with open(target, "w", encoding="utf-8", errors="surrogateescape") as f:
        f.write(text)
    before = tree_hashes(tree)
    out_dir = os.path.join(scratch, f"out{case}")
    os.mkdir(out_dir)
    if sweep:
        args = ["sweep", study, "-o", os.path.join(out_dir, "r.h5"), "--threads", "1"]
    else:
        args = ["fly", study, "--json", "-o", os.path.join(out_dir, "f.h5"), "--csv", os.path.join(out_dir, "f.csv")]
    what = f"case {case}: theo {' '.join(args)} with {os.path.relpath(target, tree)} mutated"
    try:
        r = subprocess.run([THEO, *args], capture_output=True, text=True, timeout=TIMEOUT_S,
                           errors="replace")
    except subprocess.TimeoutExpired:
        raise AssertionError(f"{what}: hang (> {TIMEOUT_S} s)")
    assert r.returncode in (0, 2), f"{what}: exit {r.returncode}\n{r.stderr[-2000:]}"
    if r.returncode == 2:
        assert "error" in r.stderr and "internal error" not in r.stderr, f"{what}: {r.stderr}"
    assert tree_hashes(tree) == before, f"{what}: an input file changed"
    left = sorted(os.listdir(out_dir))
    assert not any(".theo-writing" in n or n.endswith(".lock") for n in left), f"{what}: left {left}"
    shutil.rmtree(tree)
    shutil.rmtree(out_dir)
    return r.returncode


def main():
    seed = int(os.environ.get("THEO_TEST_SEED", str(int(time.time() * 1000) % 1000000)))
    print(f"THEO_TEST_SEED={seed} THEO_FUZZ_CASES={CASES}")
    rng = random.Random(seed)
    scratch = tempfile.mkdtemp(prefix="theo_fuzz_")
    t0 = time.time()
    try:
        pristine = os.path.join(scratch, "pristine")
        os.mkdir(pristine)
        shutil.copytree(os.path.join(SRC, "studies", "validation"), os.path.join(pristine, "validation"))
        shutil.copytree(os.path.join(SRC, "studies", "catalog"), os.path.join(pristine, "catalog"))
        codes = {0: 0, 2: 0}
        for case in range(CASES):
            codes[one_case(case, rng, pristine, scratch)] += 1
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    print(f"{CASES} mutated inputs: {codes[0]} accepted (exit 0), {codes[2]} refused (exit 2), "
          f"no signal, exit 1, hang or changed input; {time.time() - t0:.1f} s")
    # A fuzzer whose mutations are all refused (or all accepted) tests little.
    assert CASES < 50 or (codes[0] > 0 and codes[2] > 0), codes


if __name__ == "__main__":
    main()
