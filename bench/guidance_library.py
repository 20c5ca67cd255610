#!/usr/bin/python3
"""Closed-loop guidance (issue 28) on every design of the configuration library, and its cost.

Usage: /usr/bin/python3 bench/guidance_library.py build/theo [--start shroud_jettison]

1. Each study of studies/configurations/ is optimized open loop (`theo optimize`, seed 1, as the
   library answer flies it) and its best design flown again with `[guidance] mode = "upfg"` from
   --start: the cutoff's misses as fractions of 1 % of each success band (20 m, 0.38 m/s, 0.005 deg
   at 400 km: <= 1 is the target), and the final stage's propellant the guided flight needs against
   the open-loop optimum's (which burns it all): extra = -(propellant left) / (loaded) where the
   guided flight cuts off; where it runs dry first (short of the target speed by dv), the record's
   propellant_remaining_kg is minus the propellant that would close dv at its burnout mass m_f,
   m_f (exp(dv / v_e) - 1) with v_e the stage's exhaust velocity, so extra = -(that) / loaded alike
   (adding propellant at ignition would change the flight before it: a heavier stage flies a
   different rise). Target: extra <= 0.5 %.
2. Cost: configuration A's vehicle over a 21 x 21 grid of stage propellants (441 cases) on one thread,
   `theo sweep`, open loop against guided, in the same run: trajectories/s, right-hand-side
   evaluations and steps per trajectory. Target: guided <= 1.5x open loop."""
import json, os, subprocess, sys, tempfile, tomllib
import h5py, numpy as np

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
LIBRARY = os.path.join(ROOT, "studies", "configurations")


def fly(theo, study, sets):
    run = subprocess.run([theo, "fly", study, "--json"] + sum((["--set", s] for s in sets), []),
                         capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit(f"{study}: theo fly exit {run.returncode}: {run.stderr}")
    return json.loads(run.stdout)


def misses(record):
    """|altitude, speed, flight-path angle miss| in units of 1 % of each success band (the library's
    default tolerances: 0.5 % of the target altitude and speed, 0.5 deg)."""
    tol = (record["target_altitude_m"] * 0.005 * 0.01, record["target_speed_m_s"] * 0.005 * 0.01,
           np.radians(0.5) * 0.01)
    return (abs(record["altitude_miss_m"]) / tol[0], abs(record["speed_miss_m_s"]) / tol[1],
            abs(record["fpa_miss_rad"]) / tol[2])


def best_design(theo, study, out, seed=1):
    run = subprocess.run([theo, "optimize", study, "-o", out, "--threads", "2", "--seed", str(seed), "--overwrite"],
                         capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit(f"{study}: theo optimize exit {run.returncode}: {run.stderr}")
    with h5py.File(out, "r") as f:
        attrs = {k: float(v) for k, v in f["best"].attrs.items() if k != "run"}
        resolved = f.attrs["resolved_study"]
        return (attrs, bool(f.attrs["best_feasible"]), float(f["best/result/glow_kg"][0]),
                tomllib.loads(resolved.decode() if isinstance(resolved, bytes) else resolved))


def study_value(study, dotted):
    """A study's value of a dotted key, following [study] base (the fixed cores' propellants)."""
    with open(study, "rb") as f:
        table = tomllib.load(f)
    node = table
    for part in dotted.split("."):
        node = node.get(part) if isinstance(node, dict) else None
    if node is not None:
        return node
    base = table.get("study", {}).get("base")
    return study_value(os.path.join(os.path.dirname(study), base), dotted) if base else None


def final_stage_key(study):
    """The design key of the final stage's propellant: stage 2 unless the study (or a base) removes it."""
    with open(study, "rb") as f:
        meta = tomllib.load(f).get("study", {})
    if "vehicle.stage2" in meta.get("remove", []):
        return "vehicle.stage1.propellant_mass_kg"
    base = meta.get("base")
    return final_stage_key(os.path.join(os.path.dirname(study), base)) if base else "vehicle.stage2.propellant_mass_kg"


def guided_optimum(theo, study, resolved, start, tmp):
    """The study optimized with guidance: the pitch events after the guidance start (the secondary
    events from the 3rd on: Table 2.3's 183 s and 258 s, after every library vehicle's shroud
    jettison at 150-170 s) no longer variables, the propellant left >= 0. Returns (feasible, GLOW,
    the best design's guidance status, its misses in units of 1 % of each band)."""
    opt = resolved.get("optimize", {})
    upper = ("pitch.secondary[2].", "pitch.secondary[3].")
    removed = [f'optimize.{table}."{k}"' for table in ("variables", "seed_sweep")
               for k in opt.get(table, {}) if k.startswith(upper)]
    path = os.path.join(tmp, "guided.toml")
    with open(path, "w") as f:
        f.write(f'[study]\nname = "guided"\nbase = "{study}"\nremove = {json.dumps(removed)}\n'
                f'[guidance]\nmode = "upfg"\nstart = "{start}"\n'
                '[optimize.constraints]\npropellant_remaining_kg = { min = 0.0 }\n')
    out = os.path.join(tmp, "guided.h5")
    # Seeds 2 and 3 first: the spread of the three; seed 1's file is the one flown below.
    others = [best_design(theo, path, out, seed)[2] for seed in (2, 3)]
    design, feasible, glow, _ = best_design(theo, path, out)
    spread = (max(others + [glow]) - min(others + [glow])) / glow
    run = subprocess.run([theo, "fly", "--from", out, "--json"], capture_output=True, text=True, check=True)
    g = json.loads(run.stdout)
    return feasible, glow, g["guidance_status"], misses(g), len(design), spread


def library(theo, start):
    rows = []
    guided = [f'guidance.mode="upfg"', f'guidance.start="{start}"']
    with tempfile.TemporaryDirectory() as tmp:
        for name in sorted(os.listdir(LIBRARY)):
            if not name.endswith(".toml"):
                continue
            study = os.path.join(LIBRARY, name)
            design, feasible, glow, resolved = best_design(theo, study, os.path.join(tmp, "opt.h5"))
            sets = [f"{k}={int(v) if v.is_integer() else repr(v)}" for k, v in design.items()]
            open_loop = fly(theo, study, sets)
            g = fly(theo, study, sets + guided)
            key = final_stage_key(study)
            loaded = design.get(key, study_value(study, key))  # a variable, or the study's fixed value
            row = {"study": name[:-5], "feasible": feasible, "glow": glow, "status": g["guidance_status"],
                   "misses": None, "extra": None}
            if g["guidance_status"] in (2, 3):  # cut off, or run dry (the record's shortfall, negative)
                row["misses"] = misses(g)
                row["extra"] = -g["propellant_remaining_kg"] / loaded
            row["open_class"] = open_loop["target_class_name"]
            row["guided_optimum"] = guided_optimum(theo, study, resolved, start, tmp)
            rows.append(row)
    return rows


def cost(theo):
    study = os.path.join(LIBRARY, "config_a_upgraded.toml")
    rates = {}
    with tempfile.TemporaryDirectory() as tmp:
        for label, extra in (("open loop", ""), ("guided", '\n[guidance]\nmode = "upfg"\nstart = "shroud_jettison"\n')):
            path = os.path.join(tmp, f"{label.replace(' ', '_')}.toml")
            with open(path, "w") as f:
                f.write(f'[study]\nname = "cost"\nbase = "{study}"\nremove = ["sweep.axes"]\n[sweep.axes]\n'
                        'stage1_propellant_kg = { min = 1100000.0, max = 1300000.0, step = 10000.0 }\n'
                        'stage2_propellant_kg = { min = 600000.0, max = 800000.0, step = 10000.0 }\n' + extra)
            out = os.path.join(tmp, "sweep.h5")
            best = 0.0
            for _ in range(3):  # the best of three: load moves wall time, not instructions
                run = subprocess.run([theo, "sweep", path, "-o", out, "--threads", "1", "--overwrite"],
                                     capture_output=True, text=True, check=True)
                line = [l for l in run.stdout.splitlines() + run.stderr.splitlines() if l.startswith("flew ")][0]
                best = max(best, float(line.split("(")[1].split(" traj/s")[0]))
            with h5py.File(out, "r") as f:
                c = f["cases"]
                rates[label] = (best, float(np.mean(c["rhs_evaluations"][()])), float(np.mean(c["steps"][()])),
                                np.bincount(c["guidance_status"][()].astype(int), minlength=7))
    return rates


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    theo = os.path.abspath(sys.argv[1])
    start = sys.argv[sys.argv.index("--start") + 1] if "--start" in sys.argv else "shroud_jettison"
    rows = library(theo, start)
    print(f"Guided from {start}: misses in units of 1 % of each band (altitude, speed, fpa; <= 1 met), final "
          "stage's extra propellant against the open-loop optimum (<= 0.5 % met)\n")
    print("| Study | open-loop optimum | GLOW kg | guidance | misses (h, v, γ) | extra propellant |")
    print("|---|---|---:|---|---|---:|")
    names = {2: "cutoff", 3: "depleted", 4: "no convergence", 5: "boosters attached", 1: "not engaged", 6: "interrupted"}
    for r in rows:
        m = "—" if r["misses"] is None else ", ".join(f"{x:.3f}" for x in r["misses"])
        e = "—" if r["extra"] is None else f"{100 * r['extra']:+.3f} %"
        print(f"| {r['study']} | {'feasible' if r['feasible'] else 'certificate'} ({r['open_class']}) | "
              f"{r['glow']:,.0f} | {names.get(r['status'], r['status'])} | {m} | {e} |")
    print("\nOptimized with guidance (the upper-stage rates no longer variables, propellant left >= 0), seed 1 "
          "flown, seeds 1-3 compared:\n")
    print("| Study | open-loop GLOW kg | guided GLOW kg | difference | seeds 1-3 spread | feasible | guidance | "
          "misses (h, v, γ) | variables |")
    print("|---|---:|---:|---:|---:|---|---|---|---:|")
    for r in rows:
        feasible, glow, status, misses, count, spread = r["guided_optimum"]
        print(f"| {r['study']} | {r['glow']:,.0f} | {glow:,.0f} | {100 * (glow / r['glow'] - 1):+.2f} % | "
              f"{100 * spread:.3f} % | {'yes' if feasible else 'no'} | {names.get(status, status)} | "
              f"{', '.join(f'{x:.3f}' for x in misses)} | {count} |")
    rates = cost(theo)
    o, g = rates["open loop"], rates["guided"]
    print(f"\nCost (configuration A's vehicle, 441 cases, 1 thread, best of 3): open loop {o[0]:,.0f} traj/s, "
          f"{o[1]:.0f} evaluations, {o[2]:.1f} steps; guided {g[0]:,.0f} traj/s, {g[1]:.0f} evaluations, "
          f"{g[2]:.1f} steps; guided/open-loop time {o[0] / g[0]:.2f}x (guidance status counts {list(g[3])})")


if __name__ == "__main__":
    main()
