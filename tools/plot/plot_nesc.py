#!/usr/bin/python3
"""THEO over the reference tools of the NESC atmospheric check cases (NASA/TM-2015-218675).

Usage: /usr/bin/python3 tools/plot/plot_nesc.py --theo build/theo [--case 09] [--png OUT.png]
                                                [--table] [--reference DIR]

Flies studies/nesc/ with `theo fly`, compares with the reference tools at their output times
(tools/plot/nesc_reference.py: median, spread, tolerance) and
  --png    draws one case: for altitude, downrange (Earth-fixed y), down velocity and dynamic
           pressure, every tool's and THEO's difference from the tools' median over time;
  --table  prints the README table of every case (max |THEO - median| against the tools' spread).
The reference directory defaults to the project's trimmed copy, <source>/tests/data/nesc; --reference
may also name the original folder of the check cases (same layout)."""
import argparse
import os
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import nesc_reference as nesc  # noqa: E402

SOURCE = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
PANELS = ["altitude", "position y", "velocity down", "dynamic pressure"]
COLORS = {f"sim_0{k + 1}": f"C{k}" for k in range(6)}  # one colour per tool in every panel


def draw(case, times, comparison, png):
    fig, axes = plt.subplots(2, 2, figsize=(11, 7.5), sharex=True)
    for ax, name in zip(axes.flat, PANELS):
        c = comparison[name]
        for tool, values in zip(c["names"], c["values"]):
            ax.plot(times, values - c["median"], lw=2.0, color=COLORS[tool], label=f"reference {tool}")
        ax.plot(times, c["theo"] - c["median"], "k--", lw=1.6, label="THEO")
        ax.fill_between(times, -c["tolerance"], c["tolerance"], color="0.85", zorder=0,
                        label="test tolerance max(spread, floor)")
        ax.set_title(f"{name} [{c['units']}]")
        ax.set_ylabel("minus the tools' median")
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("time [s]")
    axes[0, 0].legend(fontsize=7, loc="upper left")
    fig.suptitle(f"NESC check case {case} ({nesc.CASES[case][2]}): THEO and the reference tools, "
                 "as differences from the tools' median")
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def print_table(rows_by_case):
    for case, rows in rows_by_case.items():
        print(f"\nCase {case} ({nesc.CASES[case][2]}), 301 times 0-30 s:\n")
        print("| quantity | tools | max \\|THEO − median\\| | max spread of the tools | worst deviation / tolerance "
              "| closest tool: max \\|THEO − tool\\| |")
        print("|---|---|---|---|---|---|")
        for name, units, tools, dev, spread, ratio, closest, closest_dev in rows:
            print(f"| {name} [{units}] | {tools} | {dev:.3g} | {spread:.3g} | {ratio:.2f} | {closest}: {closest_dev:.3g} |")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--theo", required=True, help="the theo binary")
    p.add_argument("--case", default="09", choices=sorted(nesc.CASES))
    p.add_argument("--png", help="picture of --case")
    p.add_argument("--table", action="store_true", help="print the README table of every case")
    p.add_argument("--reference", default=nesc.reference_dir(SOURCE))
    a = p.parse_args()
    if not os.path.isdir(a.reference):
        sys.exit(f"plot_nesc.py: reference data not found: {a.reference}")
    with tempfile.TemporaryDirectory() as tmp:
        csv_path = os.path.join(tmp, "history.csv")
        rows = {}
        for case in nesc.CASES:
            if not a.table and case != a.case:
                continue
            times, comparison = nesc.case_comparison(a.theo, SOURCE, a.reference, case, csv_path)
            rows[case] = nesc.summary_rows(comparison)
            if a.png and case == a.case:
                draw(case, times, comparison, a.png)
    if a.table:
        print_table(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
