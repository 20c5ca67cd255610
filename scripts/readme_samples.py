#!/usr/bin/python3
"""README's sample outputs, made by the build: every block between
    <!-- sample: ARGUMENTS [| OPTION: VALUE]... -->
    ```
    ...
    ```
    <!-- /sample -->
is the standard output of `theo ARGUMENTS` (or of `mpirun ... theo ...` when ARGUMENTS start with
"mpirun -np N"), run from a scratch directory that holds `studies` (this tree's) and a `build/` for
the outputs, so the paths it prints are those README shows. Options: `from: REGEX` (start at the
first line matching), `drop: REGEX` (leave out lines matching), `keep: REGEX` (only lines matching).

    scripts/readme_samples.py THEO            rewrite README.md's samples with THEO's output
    scripts/readme_samples.py THEO --check    exit 1 when a sample differs from what THEO prints

--check compares with what varies from run to run left out: durations, rates and shares of wall
time, memory, host names, and how the tasks of an MPI run fell to its ranks.
Under /usr/bin/python3 (ctest runs --check: tests/test_readme_samples.py)."""
import difflib
import os
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
README = os.path.join(ROOT, "README.md")
BLOCK = re.compile(r"(<!-- sample: (?P<spec>.*?) -->\n```\n)(?P<body>.*?)(```\n<!-- /sample -->)", re.S)

# What differs between two runs of the same command (compared as a placeholder).
VOLATILE = [
    (r"\b\d+h\d\dm\d\ds\b|\b\d+m\d\ds\b|\b\d+\.\d+s\b", "T"),           # durations (duration_text)
    (r"\(\d+(\.\d+)? s\)", "(T s)"),
    (r"\d+ traj/s", "R traj/s"),
    (r"writing \d+\.\d+% of wall time", "writing W% of wall time"),
    (r"[\d.]+ ms per chunk", "M ms per chunk"),
    (r"peak resident memory [\d.]+ MB", "peak resident memory M MB"),
    (r"rank (\d+) on \S+: (\d+) threads, .*", r"rank \1 on HOST: \2 threads, TASKS"),
    (r"received [\d.]+ MB from the other ranks \([\d.]+ bytes per case\)", "received B from the other ranks"),
]


def normalized(text):
    for pattern, placeholder in VOLATILE:
        text = re.sub(pattern, placeholder, text)
    return text


def parse(spec):
    parts = [p.strip() for p in spec.split(" | ")]
    options = {}
    for p in parts[1:]:
        key, _, value = p.partition(":")
        options[key.strip()] = value.strip()
    return parts[0].split(), options


def output(theo, words, options, scratch):
    if words[0] == "mpirun":
        root = ["--allow-run-as-root"] if os.geteuid() == 0 else []
        cmd = ["mpirun"] + root + ["--oversubscribe"] + [theo if w == "theo" else w for w in words[1:]]
    else:
        cmd = [theo] + words
    r = subprocess.run(cmd, cwd=scratch, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"readme_samples: `{' '.join(words)}` exited {r.returncode}:\n{r.stdout}\n{r.stderr}")
    lines = r.stdout.splitlines()
    if "from" in options:
        start = next(i for i, line in enumerate(lines) if re.search(options["from"], line))
        lines = lines[start:]
    if "drop" in options:
        lines = [line for line in lines if not re.search(options["drop"], line)]
    if "keep" in options:
        lines = [line for line in lines if re.search(options["keep"], line)]
    return "\n".join(lines) + "\n"


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    theo, check = os.path.abspath(sys.argv[1]), "--check" in sys.argv[2:]
    with open(README) as f:
        text = f.read()
    scratch = tempfile.mkdtemp(prefix="theo_readme_")
    try:
        os.symlink(os.path.join(ROOT, "studies"), os.path.join(scratch, "studies"))
        os.makedirs(os.path.join(scratch, "build"))
        drift, count = [], 0

        def replace(m):
            nonlocal count
            count += 1
            words, options = parse(m.group("spec"))
            body = output(theo, words, options, scratch)
            if normalized(body) != normalized(m.group("body")):
                diff = difflib.unified_diff(normalized(m.group("body")).splitlines(), normalized(body).splitlines(),
                                            "README.md", "theo", lineterm="")
                drift.append(f"sample `{m.group('spec')}`:\n" + "\n".join(diff))
            return m.group(1) + body + m.group(4)

        new_text = BLOCK.sub(replace, text)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    if count == 0:
        sys.exit("readme_samples: README.md has no sample blocks")
    if check:
        if drift:
            print("README.md's samples differ from what the build prints (scripts/readme_samples.py THEO rewrites "
                  "them):\n" + "\n\n".join(drift))
            sys.exit(1)
        print(f"{count} samples of README.md match the build's output")
        return
    with open(README, "w") as f:
        f.write(new_text)
    print(f"{count} samples of README.md rewritten ({len(drift)} had changed)")


if __name__ == "__main__":
    main()
