#!/usr/bin/python3
"""Start-up of `theo`: the time a command takes when it does almost nothing, and the shared libraries
the loader maps for it (LD_DEBUG=libs), for one or more builds side by side in one run.
    bench/bench_startup.py THEO [THEO ...] [--runs N]
Each command runs N times (default 50) per build, builds alternating; medians in ms."""
import os
import statistics
import subprocess
import sys
import time

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
VALIDATION = os.path.join(ROOT, "studies", "validation", "validation.toml")
COMMANDS = {
    "--help": ["--help"],
    "fly STUDY --json": ["fly", VALIDATION, "--json"],
    "atmosphere 0:1000:100": ["atmosphere", "--altitude", "0:1000:100"],
}


def libraries(theo, arguments):
    r = subprocess.run([theo] + arguments, capture_output=True, text=True, env=dict(os.environ, LD_DEBUG="libs"))
    return sum("calling init:" in line for line in r.stderr.splitlines())


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--runs")]
    runs = int(next((a.split("=")[1] for a in sys.argv[1:] if a.startswith("--runs=")), 50))
    if not args:
        sys.exit(__doc__)
    times = {(b, c): [] for b in args for c in COMMANDS}
    for _ in range(runs):
        for label, arguments in COMMANDS.items():
            for b in args:
                t0 = time.perf_counter()
                subprocess.run([b] + arguments, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                times[(b, label)].append(1e3 * (time.perf_counter() - t0))
    print(f"machine: {os.cpu_count()} cores; load {open('/proc/loadavg').read().split()[:3]}; {runs} runs each")
    print("| build | command | median ms | libraries loaded |")
    print("|---|---|---:|---:|")
    for b in args:
        version = subprocess.run([b, "--version"], capture_output=True, text=True).stdout.strip()
        for label, arguments in COMMANDS.items():
            print(f"| {version} | `theo {label}` | {statistics.median(times[(b, label)]):.1f} | {libraries(b, arguments)} |")


if __name__ == "__main__":
    main()
