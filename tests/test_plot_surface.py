"""`theo surface --plot` and `theo intersect --plot` end to end on a synthetic sweep file written
with h5py (the layout of io/results/sweep_file.hpp, only the columns the commands read): the CSVs that
went into the plots hold the synthetic function's values, curves on its analytic zero sets and
the known common point; the PNGs are real images. Run by ctest under /usr/bin/python3 with
THEO_BINARY set."""
import csv
import math
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

from theo_cli import THEO, check_png, rows, run


# Same synthetic sweep as tests/test_cli_surface.cpp (u, v, s normalized duration, rate, start).
M1, M2, START = [1.5e6, 1.55e6], [6e5], [7.7, 8.7, 9.7]
DURATION, RATE = np.linspace(10, 30, 11), np.linspace(0.5, 1.5, 11)


def altitude(d, r, st, m1):
    u, v, s, m = (d - 20) / 10, (r - 1) / 0.5, st - 8.7, (m1 - 1.5e6) / 5e4
    return 400000 + 20000 * (u + v) + 500 * u * v + 3000 * s + 1000 * m


def speed(d, r, st):
    return 7670 + 200 * ((d - 20) / 10 - (r - 1) / 0.5) + 10 * (st - 8.7)


def fpa_deg(d, r, st):
    return (d - 20) / 10 + 0.5 * (r - 1) / 0.5 + 0.02 * (st - 8.7)


def write_sweep(path):
    axes = [("vehicle.stage1.propellant_mass_kg", "kg", M1), ("vehicle.stage2.propellant_mass_kg", "kg", M2),
            ("pitch.primary.start_s", "s", START), ("pitch.primary.duration_s", "s", list(DURATION)),
            ("pitch.primary.rate_deg_s", "deg/s", list(RATE))]
    cols = {k: [] for k in ["altitude_m", "inertial_speed_m_s", "inertial_fpa_rad", "target_altitude_m",
                            "target_speed_m_s", "status", "case_index"] + [a[0] for a in axes]}
    k = 0
    for m1 in M1:
        for m2 in M2:
            for st in START:
                for d in DURATION:
                    for r in RATE:
                        failed = m1 == 1.5e6 and st == 8.7 and d == 30 and r == 0.5
                        for name, value in zip([a[0] for a in axes], [m1, m2, st, d, r]):
                            cols[name].append(value)
                        cols["altitude_m"].append(0.0 if failed else altitude(d, r, st, m1))
                        cols["inertial_speed_m_s"].append(speed(d, r, st))
                        cols["inertial_fpa_rad"].append(math.radians(fpa_deg(d, r, st)))
                        cols["target_altitude_m"].append(400000.0)
                        cols["target_speed_m_s"].append(7670.0)
                        cols["status"].append(2 if failed else 0)
                        cols["case_index"].append(k)
                        k += 1
    with h5py.File(path, "w") as f:
        f.attrs["grid"] = "".join(f"{n} [{u}]: " + " ".join(repr(float(v)) for v in vals) + "\n"
                                  for n, u, vals in axes)
        for n, u, vals in axes:
            f.create_dataset(f"grid/{n}", data=np.array(vals, dtype=float))
        for n, v in cols.items():
            dtype = np.int8 if n == "status" else np.int64 if n == "case_index" else float
            f.create_dataset(f"cases/{n}", data=np.array(v, dtype=dtype))


def main():
    with tempfile.TemporaryDirectory() as tmp:
        sweep = os.path.join(tmp, "sweep.h5")
        write_sweep(sweep)
        plane = ["--x", "pitch.primary.duration_s", "--y", "pitch.primary.rate_deg_s"]

        # theo surface: the CSV behind the plot is the synthetic function on the grid.
        csv_path, png = os.path.join(tmp, "plane.csv"), os.path.join(tmp, "surface.png")
        out = run(["surface", sweep] + plane + ["--fix", "vehicle.stage1.propellant_mass_kg=1500000",
                                                "--fix", "pitch.primary.start_s=8.7",
                                                "--csv", csv_path, "--plot", png])
        assert "(30, 0.5): status 2 (ground_impact)" in out, out
        data = rows(csv_path)
        assert len(data) == 121, len(data)
        for r in data:
            d, rate = float(r["x"]), float(r["y"])
            if r["status"] != "0":
                assert (d, rate) == (30.0, 0.5) and r["status"] == "2", r
                continue
            assert abs(float(r["altitude_m"]) - altitude(d, rate, 8.7, 1.5e6)) < 1e-6, r
            assert abs(float(r["inertial_speed_m_s"]) - speed(d, rate, 8.7)) < 1e-9, r
            assert abs(float(r["inertial_fpa_deg"]) - fpa_deg(d, rate, 8.7)) < 1e-12, r
        check_png(png)

        # Without --csv the temporary CSV is removed.
        png2 = os.path.join(tmp, "surface2.png")
        run(["surface", sweep] + plane + ["--fix", "vehicle.stage1.propellant_mass_kg=1.55e6,pitch.primary.start_s=7.7",
                                          "--plot", png2])
        check_png(png2)
        assert not os.path.exists(png2 + ".csv"), "temporary CSV left behind"

        # Missing --fix for a multi-valued axis: exit 2 with the available values.
        out = run(["surface", sweep] + plane + ["--fix", "pitch.primary.start_s=8.7"], expect=2)
        assert "available: 1500000, 1550000" in out, out

        # theo intersect: every curve point on its analytic zero set, candidate at (20, 1) for 8.7 s.
        curves, cands = os.path.join(tmp, "curves.csv"), os.path.join(tmp, "cands.csv")
        png3 = os.path.join(tmp, "intersect.png")
        out = run(["intersect", sweep] + plane + ["--group-by", "pitch.primary.start_s",
                                                  "--fix", "vehicle.stage1.propellant_mass_kg=1500000",
                                                  "--csv", curves, "--candidates", cands, "--plot", png3])
        check_png(png3)
        for f in (png3 + ".missing.csv", png3 + ".curves.csv", png3 + ".candidates.csv"):
            assert not os.path.exists(f), f"temporary {f} left behind"
        curve_rows = rows(curves)
        groups = {(r["group"], r["quantity"]) for r in curve_rows}
        assert len(groups) == 9, groups
        for r in curve_rows:
            d, rate, st = float(r["x"]), float(r["y"]), float(r["group"])
            residual = {"altitude_m": altitude(d, rate, st, 1.5e6) - 400000,
                        "inertial_speed_m_s": speed(d, rate, st) - 7670,
                        "inertial_fpa_deg": fpa_deg(d, rate, st)}[r["quantity"]]
            assert abs(residual) < 1e-6, (r, residual)
            # The failed case's cells (x in [28, 30], y in [0.5, 0.6]) are not traced through.
            if r["group"] == "8.7":
                assert not (28 < d < 30 and 0.5 < rate < 0.6), r
        candidates = rows(cands)
        at_87 = [r for r in candidates if r["group"] == "8.7"]
        assert len(at_87) == 1, candidates
        assert abs(float(at_87[0]["x"]) - 20) < 1e-6 and abs(float(at_87[0]["y"]) - 1) < 1e-7, at_87
        for r in candidates:
            d, rate, st = float(r["x"]), float(r["y"]), float(r["group"])
            assert abs(altitude(d, rate, st, 1.5e6) - 400000) <= 2000, r
            assert abs(speed(d, rate, st) - 7670) <= 0.005 * 7670, r
            assert abs(fpa_deg(d, rate, st)) <= 0.5, r
            assert abs(float(r["inertial_fpa_deg"]) - fpa_deg(d, rate, st)) < 1e-9, r
    print("plot_surface / plot_intersections: OK")


if __name__ == "__main__":
    main()
