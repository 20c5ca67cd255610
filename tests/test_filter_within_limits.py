"""`theo filter --within-limits --top N` and `theo export --within-limits --top N`: the ranked table
of the lightest successful cases within the limits, checked against a numpy recomputation from
/cases (success by the thesis's §2.5.1 tolerances, limits of the study, margins limit - maximum from the record).
Listing is looking: `theo filter --top` with the tolerances the file's /filter already has leaves the
file byte for byte as it was; other tolerances rewrite /filter. Run by ctest under /usr/bin/python3 with THEO_BINARY and THEO_SOURCE_DIR set."""
import csv
import hashlib
import math
import os
import shutil
import tempfile

import h5py
import numpy as np

from theo_cli import run

SRC = os.environ["THEO_SOURCE_DIR"]
VALIDATION = os.path.join(SRC, "studies", "validation", "validation.toml")
TMP = tempfile.mkdtemp(prefix="theo_filter_top_")
PSF, DEG = 47.880258980335840, math.pi / 180
# Alpha limit relaxed and q*alpha limit tight: some successes respect the limits, some do not.
Q_MAX, ALPHA_MAX, QALPHA_MAX = 800 * PSF, 30 * DEG, 146.2 * PSF * DEG
STUDY = f"""[study]
name = "filter_top"
base = "{VALIDATION}"

[limits]
max_angle_of_attack_deg = 30.0
max_q_alpha_deg_psf = 146.2

[sweep.axes]
"vehicle.payload_mass_kg" = {{ values = [143000.0, 144000.0, 145000.0] }}
pitch_length_s = {{ min = 9.5, max = 16.5, step = 1.0 }}
pitch_rate_deg_s = {{ min = -0.39, max = -0.45, step = -0.01 }}
"pitch.secondary[3].rate_deg_s" = {{ values = [-0.15, -0.16] }}
"""

try:
    study = os.path.join(TMP, "s.toml")
    with open(study, "w") as f:
        f.write(STUDY)
    h5 = os.path.join(TMP, "s.h5")
    run(["sweep", study, "-o", h5])
    with h5py.File(h5, "r") as f:
        c = {k: f["cases"][k][:] for k in f["cases"]}
    ok = ((c["status"] == 0) & (np.abs(c["altitude_miss_m"]) <= 0.005 * c["target_altitude_m"])
          & (np.abs(c["speed_miss_m_s"]) <= 0.005 * c["target_speed_m_s"])
          & (np.abs(c["fpa_miss_rad"]) <= 0.5 * DEG))
    limits = ((c["max_dynamic_pressure_pa"] <= Q_MAX) & (c["max_alpha_rad"] <= ALPHA_MAX)
              & (c["max_q_alpha_pa_rad"] <= QALPHA_MAX))
    def digest():
        with open(h5, "rb") as f:
            return hashlib.sha256(f.read()).hexdigest()
    before = digest()
    for within, selected in ((True, np.flatnonzero(ok & limits)), (False, np.flatnonzero(ok))):
        assert len(selected) >= 2, selected
        expected = selected[np.argsort(c["glow_kg"][selected], kind="stable")]
        flag = ["--within-limits"] if within else []
        out = run(["filter", h5, "--top", "50"] + flag)
        table = out[out.index("lightest"):].splitlines()[2:]
        assert [int(line.split()[1]) for line in table] == list(expected), (out, expected)
        out_csv = os.path.join(TMP, "top.csv")
        run(["export", h5, "--csv", out_csv, "--top", "2", "--overwrite"] + flag)
        with open(out_csv) as f:
            rows = list(csv.DictReader(f))
        assert [int(r["rank"]) for r in rows] == [1, 2]
        assert [int(float(r["case_index"])) for r in rows] == list(expected[:2])
        margins = ("dynamic_pressure_margin_pa", "alpha_margin_rad", "q_alpha_margin_pa_rad")
        for r in rows:
            i = int(float(r["case_index"]))
            # The record's margins, limit - maximum (rounding of the subtraction only).
            for margin, peak, limit in zip(margins, ("max_dynamic_pressure_pa", "max_alpha_rad", "max_q_alpha_pa_rad"),
                                           (Q_MAX, ALPHA_MAX, QALPHA_MAX)):
                assert abs(float(r[margin]) - (limit - c[peak][i])) <= 1e-12 * limit, (margin, r[margin])
            if within:
                assert min(float(r[k]) for k in margins) >= 0
        # The table prints the same margins at the edge: q psf / alpha deg / q*alpha deg psf.
        first = table[0].split()
        i = expected[0]
        assert abs(float(first[7]) - (Q_MAX - c["max_dynamic_pressure_pa"][i]) / PSF) <= 0.05, first
        assert abs(float(first[9]) - (ALPHA_MAX - c["max_alpha_rad"][i]) / DEG) <= 0.005, first
        assert abs(float(first[11]) - (QALPHA_MAX - c["max_q_alpha_pa_rad"][i]) / (PSF * DEG)) <= 0.5, first
    assert digest() == before, "theo filter --top rewrote the file it only listed"
    out = run(["filter", h5, "--top", "3", "--fpa-tol-deg", "0.6"])  # other tolerances: a new /filter
    assert "unchanged" not in out and digest() != before
    with h5py.File(h5, "r") as f:
        assert abs(f["filter"].attrs["flight_path_angle_deg"] - 0.6) < 1e-12
    out_csv = os.path.join(TMP, "wl.csv")
    run(["filter", h5])  # back to the study's tolerances
    run(["export", h5, "--csv", out_csv, "--within-limits"])
    with open(out_csv) as f:
        assert [int(float(r["case_index"])) for r in csv.DictReader(f)] == list(np.flatnonzero(ok & limits))
    print("ok")
finally:
    shutil.rmtree(TMP, ignore_errors=True)
