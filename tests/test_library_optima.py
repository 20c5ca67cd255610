"""Every study of the configuration library gets an answer a designer can use (issue 26 §3, §4):
`theo optimize` of each (its own [optimize] table, seed 1) ends either with a feasible optimum
whose /best passes the within-limits verdict `theo fly --from` gives (one verdict: q, alpha and
q*alpha each within its limit, on target to the optimizer's fraction of each band, recomputed
here from the flown record), or with a /certificate naming the constraints violated at the
least-violation design, each violated one's excess > 0 and each other's <= 0. D 100 t's optimum is
the thesis's case 3dd (3 P80: its GLOW depends on the booster count alone); with the 130 t box's
unchained 4th pitch event seed 1 ended at 4 P80.
Run by ctest under /usr/bin/python3 with THEO_BINARY and THEO_SOURCE_DIR set."""
import glob
import json
import os
import shutil
import subprocess

import h5py

from theo_cli import THEO, ScratchDir, run

SRC = os.environ["THEO_SOURCE_DIR"]
# Studies whose search leaves the thesis's design fixed but for an integer choice, so that the
# optimum is the thesis's selection: booster count and GLOW (Table 7.30 case 3dd, 2,301,634 kg; THEO's
# mass sum within 5e-4 of the printed GLOW, as tests/test_study_library.cpp checks every design).
THESIS_DESIGN = {"config_d_p80_100t": (3, 2301634.0)}


def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def main():
    tmp = ScratchDir("theo_library_")
    try:
        studies = sorted(glob.glob(os.path.join(SRC, "studies", "configurations", "*.toml")))
        assert len(studies) >= 12, studies
        answers = []
        for study in studies:
            name = os.path.basename(study)[:-5]
            out = tmp.path(name + ".h5")
            run(["optimize", study, "-o", out, "--threads", "2"])
            with h5py.File(out, "r") as f:
                assert f.attrs["best_run"] >= 0, name
                feasible = bool(f.attrs["best_feasible"])
                fraction = float(f.attrs["target_fraction"])
                if feasible:
                    assert "certificate" not in f, name
                    fly = subprocess.run([THEO, "fly", "--from", out, "--json"], capture_output=True, text=True)
                    assert fly.returncode == 0, (name, fly.stderr)
                    record = json.loads(fly.stdout)
                    for k in ("dynamic_pressure_ok", "alpha_ok", "q_alpha_ok"):
                        assert record[k] == 1, (name, k, record[k])
                    # On target to the optimizer's fraction of each [tolerances] band (0.5 %, 0.5 %, 0.5 deg).
                    assert abs(record["altitude_miss_m"]) <= fraction * 0.005 * record["target_altitude_m"] * (1 + 1e-9), name
                    assert abs(record["speed_miss_m_s"]) <= fraction * 0.005 * record["target_speed_m_s"] * (1 + 1e-9), name
                    assert record["glow_kg"] == float(f["best/result/glow_kg"][0]), name
                    if name in THESIS_DESIGN:  # the thesis's selected design, found (not a heavier one)
                        boosters, glow_kg = THESIS_DESIGN[name]
                        assert f["best"].attrs["vehicle.boosters.count"] == boosters, name
                        assert abs(record["glow_kg"] - glow_kg) <= 5e-4 * glow_kg, (name, record["glow_kg"])
                else:
                    c = f["certificate"]
                    states = [text(s) for s in c["constraints/state"][()]]
                    excess = list(c["constraints/excess"][()])
                    assert "violated" in states, name
                    for s, e in zip(states, excess):
                        assert (e > 0) == (s == "violated"), (name, s, e)
            answers.append(f"{name}: {'feasible' if feasible else 'certificate'}")
        print("\n".join(answers))
    finally:
        shutil.rmtree(tmp.dir, ignore_errors=True)


if __name__ == "__main__":
    main()
