"""The certificate where no design exists (issue 26 §3), on configuration A's optimization with its
max q limit lowered to 500 psf (the optimum rides 800 psf: no design inside the bounds flies under
500 psf). Checked against the file's own numbers and against independent optimizations:

  (a) the file says infeasible (best_feasible 0) and has /certificate; each constraint's excess is
      recomputed from /best/result (max q / limit - 1, |miss| / band - target_fraction) to 1e-12;
      max q is violated and among relaxed_limits; the printed report names it.
  (b) every relaxation row's limit is its factor times the study's limit (500 psf in Pa), and the
      factors are 1.025 ... 1.3 for each start.
  (c) each factor's chosen run is its lightest feasible one; relaxing a constraint cannot raise the minimum: the feasible rows' GLOW does not rise with the
      factor (0.1 %: local solves); and the row at factor 1.2 (600 psf) is the optimum of the same
      study flown with a 600 psf limit from the start, to 0.1 % of GLOW (an independent run).
  (d) a feasible optimization (that 600 psf run) writes no /certificate.
Run by ctest under /usr/bin/python3 with THEO_BINARY and THEO_SOURCE_DIR set."""
import os
import shutil

import h5py
import numpy as np

from theo_cli import ScratchDir, run

SRC = os.environ["THEO_SOURCE_DIR"]
STUDY = os.path.join(SRC, "studies", "optimize", "config_a_optimize.toml")
PA_PER_PSF = 47.88025898033584  # engine/core/units.hpp
FACTORS = [1.025, 1.05, 1.1, 1.15, 1.2, 1.3]  # engine/optimize/limit_relaxation.hpp


def optimize(out, limit_psf):
    # SLSQP from the seed sweep alone keeps the test short; the certificate is the same code either way.
    return run(["optimize", STUDY, "-o", out, "--set", f"limits.max_dynamic_pressure_psf={limit_psf}",
                "--set", "optimize.global=none"])


def main():
    tmp = ScratchDir("theo_certificate_")
    try:
        low, direct = tmp.path("q500.h5"), tmp.path("q600.h5")
        report = optimize(low, 500)
        optimize(direct, 600)
        with h5py.File(low, "r") as f:
            assert f.attrs["best_feasible"] == 0
            assert "certificate" in f
            c = f["certificate"]
            r = {k: float(f["best/result"][k][0]) for k in f["best/result"]}
            names = [n.decode() if isinstance(n, bytes) else n for n in c["constraints/name"][()]]
            excess = dict(zip(names, c["constraints/excess"][()]))
            limit_pa = 500 * PA_PER_PSF
            fraction = float(f.attrs["target_fraction"])
            # (a) the excesses from the record: q over its limit, the speed miss over its band
            # ([tolerances] velocity 0.5 % of the circular speed).
            q_excess = r["max_dynamic_pressure_pa"] / limit_pa - 1
            assert abs(excess["max_dynamic_pressure / limit - 1"] - q_excess) < 1e-12, (excess, q_excess)
            assert q_excess > 0
            speed = abs(r["speed_miss_m_s"]) / (0.005 * r["target_speed_m_s"]) - fraction
            assert abs(excess["speed_miss / band"] - speed) < 1e-12 * max(1.0, abs(speed)), (excess, speed)
            limits = c.attrs["relaxed_limits"]
            limits = (limits.decode() if isinstance(limits, bytes) else limits).split()
            assert "max_dynamic_pressure_psf" in limits, limits
            assert "certificate: no design inside the bounds meets every constraint" in report
            assert "cheapest relaxation of max_dynamic_pressure_psf (study: 500.00 psf)" in report
            # (b) the relaxation rows of max q.
            rel = {k: c["relaxation"][k][()] for k in c["relaxation"]}
            q_rows = np.flatnonzero(rel["limit_index"] == limits.index("max_dynamic_pressure_psf"))
            assert len(q_rows) % len(FACTORS) == 0 and len(q_rows) > 0
            starts = len(q_rows) // len(FACTORS)
            assert list(rel["factor"][q_rows]) == [x for x in FACTORS for _ in range(starts)]
            assert np.all(rel["study_limit"][q_rows] == limit_pa)
            assert np.all(rel["limit"][q_rows] == limit_pa * rel["factor"][q_rows])
            # (c) the curve: the lightest feasible design at each factor, the one the file marks chosen.
            for x in FACTORS:
                rows_x = q_rows[rel["factor"][q_rows] == x]
                chosen = rows_x[rel["chosen"][rows_x] == 1]
                assert len(chosen) == 1, (x, rel["chosen"][rows_x])
                feasible_x = rows_x[rel["feasible"][rows_x] == 1]
                if len(feasible_x):
                    assert rel["feasible"][chosen[0]] == 1
                    assert rel["objective"][chosen[0]] == rel["objective"][feasible_x].min()
            best = {}
            for i in q_rows:
                if rel["feasible"][i]:
                    factor = float(rel["factor"][i])
                    best[factor] = min(best.get(factor, np.inf), float(rel["objective"][i]))
            assert 1.2 in best and 1.3 in best, best
            curve = [best[x] for x in FACTORS if x in best]
            for a, b in zip(curve, curve[1:]):
                assert b <= a * 1.001, curve
        with h5py.File(direct, "r") as f:
            assert f.attrs["best_feasible"] == 1
            assert "certificate" not in f  # (d)
            glow = float(f["best/result/glow_kg"][0])
        assert abs(best[1.2] - glow) <= 1e-3 * glow, (best[1.2], glow)
        print(f"certificate: q excess {q_excess:+.4f}, curve {[round(x) for x in curve]} kg, "
              f"600 psf direct {glow:.0f} kg")
    finally:
        shutil.rmtree(tmp.dir, ignore_errors=True)


if __name__ == "__main__":
    main()
