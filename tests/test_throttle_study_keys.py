"""State-triggered throttle events as study keys (issue 26) on configuration E (two stages, no
boosters: with boosters a change inside a step is located on the step's smooth projection of their
thrust curve, BoosterStepCurve, and holds the level only to that projection's error):

  (a) a dynamic-pressure window given in psf: the history's rows at its two changes have q equal to
      the level (psf x 47.880... Pa/psf, units::kPascalPerPsf) to within the event tolerance times
      q's rate there, and the stage-1 mass flow inside is level x its flow outside;
  (b) a Mach window: the rows at its changes have the Mach number at its edges;
  (c) a throttle event of two forms, a stage mixing time windows and state-triggered ones, a time
      window on stage 2 after a state-throttled stage 1, an end Mach below the start: exit 2, the
      message naming the file, the key path, the value and what was expected.

Run by ctest under /usr/bin/python3 with THEO_BINARY and THEO_SOURCE_DIR set."""
import os

from theo_cli import ScratchDir, rows, run

SRC = os.environ["THEO_SOURCE_DIR"]
CONFIG_E = os.path.join(SRC, "studies", "configurations", "config_e_two_stage_130t.toml")
# engine/core/units.hpp: lbf / ft^2, 4.4482216152605 N / 0.3048^2 m^2 (exact by definition).
PASCAL_PER_PSF = 4.4482216152605 / 0.3048 ** 2
EVENT_TIME_TOLERANCE = 1e-10  # engine/integrators/ode.hpp kEventTimeTolerance, relative to max(1 s, t)
THROTTLE_CHANGE = 16  # engine/flight/flight_history.hpp kEventThrottleChange
tmp = ScratchDir("theo_throttle_keys_")


def study(name, stage_text, extra=""):
    return tmp.write(name + ".toml", f'[study]\nname = "{name}"\nbase = "{CONFIG_E}"\n'
                                     f'[vehicle.stage1]\n{stage_text}\n{extra}')


def changes(history):
    """The (before, after) row pairs at each throttle change (two rows at its instant)."""
    out = []
    for a, b in zip(history, history[1:]):
        if int(float(b["events"])) & THROTTLE_CHANGE and a["time_s"] == b["time_s"]:
            out.append((a, b))
    return out


def rate(history, key, t):
    """d(key)/dt from the rows either side of t."""
    before = [r for r in history if float(r["time_s"]) < t][-1]
    after = [r for r in history if float(r["time_s"]) > t][0]
    return (float(after[key]) - float(before[key])) / (float(after["time_s"]) - float(before["time_s"]))


def check_edge(history, pair, key, edge):
    before, after = pair
    t = float(after["time_s"])
    bound = 2.0 * abs(rate(history, key, t)) * EVENT_TIME_TOLERANCE * max(1.0, t)
    assert float(before[key]) == float(after[key]), pair
    assert abs(float(after[key]) - edge) <= bound, (t, after[key], edge, bound)


def fly_history(path):
    out = tmp.path(os.path.basename(path) + ".csv")
    run(["fly", path, "--csv", out])
    return rows(out)


# (a) q above 500 psf at 0.7: down as q rises through it, back up as it falls through it.
history = fly_history(study("q_window", "throttle_events = [{ above_dynamic_pressure_psf = 500, level = 0.7 }]"))
pairs = changes(history)
assert len(pairs) == 2, pairs
for pair in pairs:
    check_edge(history, pair, "dynamic_pressure_pa", 500.0 * PASCAL_PER_PSF)
(down_before, down_after), (up_before, up_after) = pairs
# Stage 1's flow: level x its own inside, its own outside.
for before, after in ((down_before, down_after), (up_after, up_before)):
    ratio = float(after["mass_flow_kg_s"]) / float(before["mass_flow_kg_s"])
    assert abs(ratio - 0.7) <= 1e-14, (before["time_s"], ratio)

# (b) a Mach window from 0.8 to 1.6.
history = fly_history(study("mach_window", "throttle_events = [{ start_mach = 0.8, end_mach = 1.6, level = 0.7 }]"))
pairs = changes(history)
assert len(pairs) == 2, pairs
check_edge(history, pairs[0], "mach", 0.8)
check_edge(history, pairs[1], "mach", 1.6)


# (c) refused: exit 2 with file, key path, value and what was expected.
def refused(name, stage_text, extra, *expected):
    path = study(name, stage_text, extra)
    out = run(["fly", path], expect=2)
    assert path in out, out
    for text in expected:
        assert text in out, (text, out)


refused("two_forms", "throttle_events = [{ start_mach = 0.8, end_mach = 1.6, above_dynamic_pressure_psf = 650, level = 0.7 }]",
        "", "vehicle.stage1.throttle_events[0].above_dynamic_pressure_psf = 650",
        "exactly one form: this one is a Mach window (start_mach, end_mach)")
refused("time_and_q", "throttle_events = [{ start_s = 30, duration_s = 10, above_dynamic_pressure_psf = 650, level = 0.7 }]",
        "", "vehicle.stage1.throttle_events[0].above_dynamic_pressure_psf = 650", "a time window (start_s, duration_s)")
refused("mixed_stage", "throttle_events = [{ above_dynamic_pressure_psf = 650, level = 0.7 }, { start_s = 90, duration_s = 10, level = 0.8 }]",
        "", "vehicle.stage1.throttle_events[1].start_s = 90", "all time windows (start_s, duration_s) or all state-triggered")
refused("timed_stage2", "throttle_events = [{ start_mach = 0.8, end_mach = 1.6, level = 0.7 }]",
        "[vehicle.stage2]\nthrottle_events = [{ start_s = 200, duration_s = 10, level = 0.8 }]\n",
        "vehicle.stage2.throttle_events[0].start_s = 200", "a Mach or dynamic-pressure window")
refused("mach_backwards", "throttle_events = [{ start_mach = 1.6, end_mach = 0.8, level = 0.7 }]",
        "", "vehicle.stage1.throttle_events[0].end_mach = 0.8", "> start_mach (1.6)")
refused("q_zero", "throttle_events = [{ above_dynamic_pressure_psf = 0, level = 0.7 }]",
        "", "vehicle.stage1.throttle_events[0].above_dynamic_pressure_psf = 0", "> 0")
print("ok")
