#!/usr/bin/env python3
"""Limit extremes of random Table 2.4 cases at the study's tolerance against a converged reference
(issue 10: "every limit extreme within the accuracy of the limits issue").

Usage: /usr/bin/python3 bench/limit_extremes.py [THEO_BINARY] [SEED] [CASES]

Flies CASES (default 40) random cases of studies/sweeps/table_2_4_validation.toml, drawn with
Python's random.Random(SEED) (default 3), with `theo fly --case N --json`: once as the study sets
the integrator, once as the reference (relative tolerance 1e-12, max step 0.25 s, Dormand-Prince on
every step: the bench_accuracy reference). Prints the worst relative error of max q, max |alpha|,
max q*|alpha| and max heating over all cases and over those whose reference burns out above
100 km (the others fall back into the atmosphere: ill-conditioned, see bench/README.md).
"""
import json
import random
import subprocess
import sys

THEO = sys.argv[1] if len(sys.argv) > 1 else "build/theo"
SEED = int(sys.argv[2]) if len(sys.argv) > 2 else 3
CASES = int(sys.argv[3]) if len(sys.argv) > 3 else 40
STUDY = "studies/sweeps/table_2_4_validation.toml"
GRID_CASES = 694980  # 11 x 12 x 27 x 15 x 13, the study file's axes
# IntegratorOptions::converged_reference (engine/integrators/integrator_options.hpp) as study keys: the
# CLI has no flag for it, so this mirrors its constants.
REFERENCE = ["--set", "integrator.relative_tolerance=1e-12",
             "--set", "integrator.relative_tolerance_after_boosters=1e-12", "--set", "integrator.max_step_s=0.25",
             "--set", "integrator.low_order_forced_steps=false"]
EXTREMES = ["max_dynamic_pressure_pa", "max_alpha_rad", "max_q_alpha_pa_rad", "max_heating_w_m2"]
HIGH_BURNOUT_M = 100e3


def fly(case, extra):
    out = subprocess.run([THEO, "fly", STUDY, "--case", str(case), "--json"] + extra,
                         capture_output=True, text=True, check=True).stdout
    return json.loads(out)


def main():
    cases = random.Random(SEED).sample(range(GRID_CASES), CASES)
    worst = {k: (0.0, None) for k in EXTREMES}
    worst_high = {k: (0.0, None) for k in EXTREMES}
    for case in cases:
        flown, reference = fly(case, []), fly(case, REFERENCE)
        for k in EXTREMES:
            if not reference[k] or reference[k] <= 0:
                continue  # never positive (e.g. alpha in a flight that never pitched)
            error = abs(flown[k] - reference[k]) / reference[k]
            if error > worst[k][0]:
                worst[k] = (error, case)
            if reference["altitude_m"] > HIGH_BURNOUT_M and error > worst_high[k][0]:
                worst_high[k] = (error, case)
    print(f"{CASES} cases, seed {SEED}, {THEO}")
    for k in EXTREMES:
        print(f"{k}: worst relative error {worst[k][0]:.2e} (case {worst[k][1]}); "
              f"burnouts above 100 km {worst_high[k][0]:.2e} (case {worst_high[k][1]})")


if __name__ == "__main__":
    main()
