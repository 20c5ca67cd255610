#!/usr/bin/python3
"""Plot one THEO flight (`theo fly STUDY.toml -o FLIGHT.h5`, or a flight group of another THEO file):
time histories of altitude, speed, flight-path angle, dynamic pressure, angle of attack, q*alpha,
thrust, mass, pitch attitude (pitch angle delta and flight-path angle), axial load factor and
downrange distance, with the structural limits the flight was checked against (thesis Figs. 7.10 /
7.21) and a mark on every time axis at every event instant (the history's `events` column: lift-off,
each pitch event's start and end, realignment, each throttle change, booster separation, staging,
stage-2 ignition, shroud jettison).

Usage: /usr/bin/python3 plot_flight.py FLIGHT.h5 [--group GROUP] [--png OUT.png] [--csv DATA.csv]
                                       [--panels altitude,velocity,...] [--units si|thesis]
--group: the group holding the histories and /result (default flight; an optimization file's
best, a sweep file's top/min_glow). Normally run by `theo plot`, which validates the file first.

Limits come from the file's limit_* attributes (SI): the limits the flight was checked against,
base studies, --set overrides and defaults included (io/results/flight_output.hpp). The alpha limit
applies only below angle_of_attack_ceiling_m: it is drawn, and the panel shaded, only while the
vehicle is below the ceiling. --csv writes exactly the plotted numbers in the plotted
units; limits and events are '#' lines of the form "# limit NAME = VALUE" / "# event NAME = VALUE",
an event's NAME its kind and its count of that kind ("pitch_start_2_s": the second pitch event's start).
"""
import argparse
import csv
import math
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# Exact definitions, as engine/core/units.hpp: 1 lbf = 4.4482216152605 N, 1 ft = 0.3048 m.
PA_PER_PSF = 4.4482216152605 / (0.3048 * 0.3048)
DEG_PER_RAD = 180.0 / math.pi

# Root attributes holding the structural limits flown (io/results/flight_output.hpp), SI.
LIMIT_ATTRIBUTES = ["limit_max_dynamic_pressure_pa", "limit_max_angle_of_attack_rad",
                    "limit_angle_of_attack_ceiling_m", "limit_max_q_alpha_pa_rad",
                    "limit_max_axial_acceleration_g"]

PANELS = ["altitude", "velocity", "fpa", "q", "alpha", "qalpha", "thrust", "mass", "pitch", "gload",
          "downrange"]

# The history's `events` bits (engine/flight/flight_history.hpp HistoryEvent), drawn as vertical
# lines: (bit, name, label, colour, line style).
EVENTS = [
    (1, "liftoff", "lift-off", "tab:green", "-"),
    (2, "pitch_start", "pitch start", "tab:purple", "--"),
    (4, "pitch_end", "pitch end", "tab:purple", ":"),
    (8, "realigned", "realigned", "tab:pink", ":"),
    (16, "throttle_change", "throttle change", "tab:olive", "-"),
    (32, "booster_separation", "booster sep.", "tab:brown", "-."),
    (64, "stage_separation", "stage sep.", "tab:red", "-."),
    (128, "stage2_ignition", "stage 2 ignition", "tab:orange", "-."),
    (256, "shroud_jettison", "shroud jettison", "tab:gray", "--"),
    (512, "guidance_start", "guidance engaged", "tab:cyan", "-"),
    (1024, "guidance_cutoff", "guidance cutoff", "tab:blue", "-"),
]


def event_instants(time, events):
    """[(name, time)] of every event instant of the history, in time order, named by kind and count
    ("pitch_start_2_s"); the row after an instant's events carries their bits."""
    out, count = [], {}
    for t, bits in zip(time, events.astype(np.int64)):
        for bit, name, *_ in EVENTS:
            if bits & bit:
                count[name] = count.get(name, 0) + 1
                out.append((f"{name}_{count[name]}_s", float(t)))
    return out


def event_style(event_name):
    """(label, colour, line style) of an event_instants name."""
    kind = event_name.rsplit("_", 2)[0]
    _, _, label, color, style = next(e for e in EVENTS if e[1] == kind)
    return label, color, style


def fail(message):
    print(f"plot_flight.py: error: {message}", file=sys.stderr)
    sys.exit(2)


def text_attribute(obj, name):
    value = obj.attrs.get(name, "")
    return value.decode() if isinstance(value, bytes) else str(value)


def read_flight(path, group):
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        fail(f"{path}: cannot open as HDF5 ({e})")
    with f:
        if group not in f or "time_s" not in f[group] or "result" not in f[group]:
            fail(f"{path}: no THEO flight in /{group} (no /{group}/time_s or /{group}/result)")
        g = f[group]
        columns = {name: np.asarray(g[name][()], dtype=float)
                   for name in g if isinstance(g[name], h5py.Dataset)}
        result = {name: float(g["result"][name][0]) for name in g["result"]}
        status = text_attribute(g["result"], "status_name")
        target = text_attribute(g["result"], "target_class_name")
        meta = {name: text_attribute(f, name) for name in ("study_name", "engine_version")}
        missing = [name for name in LIMIT_ATTRIBUTES if name not in f.attrs]
        if missing:
            fail(f"{path}: no {missing[0]} attribute (the limits the flight was checked against)")
        limits = {name[len("limit_"):]: float(f.attrs[name]) for name in LIMIT_ATTRIBUTES}
    return columns, result, status, target, meta, limits


def below_ceiling_spans(time, altitude, ceiling):
    """[start, end] time spans where altitude < ceiling (ends at the crossing rows)."""
    below = altitude < ceiling
    spans, start = [], None
    for i, b in enumerate(below):
        if b and start is None:
            start = time[i]
        if not b and start is not None:
            spans.append((start, time[i]))
            start = None
    if start is not None:
        spans.append((start, time[-1]))
    return spans


class Series:
    """One plotted curve: CSV column name, label, values in plot units."""

    def __init__(self, column, label, values, style="-", color=None, scale=1.0):
        self.column, self.label, self.values = column, label, values
        self.style, self.color, self.scale = style, color, scale


def build_panels(names, c, units, limits):
    """Per panel: title, y label, series, horizontal limit lines [(name, value, label)]."""
    thesis = units == "thesis"
    q_scale = 1.0 / PA_PER_PSF if thesis else 1.0e-3
    q_unit = "psf" if thesis else "kPa"
    qa_unit = "deg psf" if thesis else "kPa deg"
    q_col = "dynamic_pressure_psf" if thesis else "dynamic_pressure_kpa"
    qa_col = "q_alpha_deg_psf" if thesis else "q_alpha_kpa_deg"
    q_limit = limits["max_dynamic_pressure_pa"] * q_scale
    qa_limit = limits["max_q_alpha_pa_rad"] * DEG_PER_RAD * q_scale
    a_limit = limits["max_angle_of_attack_rad"] * DEG_PER_RAD
    ceiling_km = limits["angle_of_attack_ceiling_m"] / 1000.0
    g_limit = limits["max_axial_acceleration_g"]
    spec = {
        "altitude": ("Altitude", "altitude [km]",
                     [Series("altitude_km", "altitude", c["altitude_m"] / 1000.0, color="tab:blue")],
                     [("alpha_ceiling_km", ceiling_km, f"α-limit ceiling {ceiling_km:g} km")]),
        "velocity": ("Velocity", "speed [m/s]",
                     [Series("relative_speed_m_s", "relative", c["relative_speed_m_s"], color="tab:blue"),
                      Series("inertial_speed_m_s", "inertial", c["inertial_speed_m_s"], "--",
                             "tab:orange")], []),
        "fpa": ("Flight-path angle", "γ [deg]",
                [Series("relative_fpa_deg", "relative", c["relative_fpa_rad"] * DEG_PER_RAD,
                        color="tab:blue"),
                 Series("inertial_fpa_deg", "inertial", c["inertial_fpa_rad"] * DEG_PER_RAD, "--",
                        "tab:orange")], []),
        "q": ("Dynamic pressure", f"q [{q_unit}]",
              [Series(q_col, "q", c["dynamic_pressure_pa"] * q_scale, color="tab:blue",
                             scale=q_scale)],
              [("max_dynamic_pressure_" + q_unit.replace(" ", "_").lower(), q_limit,
                f"limit {q_limit:.4g} {q_unit}")]),
        "alpha": ("Angle of attack", "α [deg]",
                  [Series("alpha_deg", "α", c["alpha_rad"] * DEG_PER_RAD, color="tab:blue")],
                  [("max_angle_of_attack_deg", a_limit,
                    f"limit ±{a_limit:g} deg below {ceiling_km:g} km")]),
        "qalpha": ("Dynamic pressure × angle of attack", f"q·|α| [{qa_unit}]",
                   [Series(qa_col, "q·|α|", c["q_alpha_pa_rad"] * DEG_PER_RAD * q_scale,
                           color="tab:blue", scale=q_scale)],
                   [("max_q_alpha_" + qa_unit.replace(" ", "_").lower(), qa_limit,
                     f"limit {qa_limit:.4g} {qa_unit}")]),
        "thrust": ("Thrust", "thrust [MN]",
                   [Series("thrust_mn", "thrust", c["thrust_n"] * 1.0e-6, color="tab:blue")], []),
        "mass": ("Mass", "mass [t]",
                 [Series("mass_t", "mass", c["mass_kg"] * 1.0e-3, color="tab:blue")], []),
        "pitch": ("Pitch attitude", "angle [deg]",
                  [Series("pitch_deg", "pitch angle δ", c["pitch_rad"] * DEG_PER_RAD, color="tab:blue"),
                   Series("relative_fpa_deg", "flight-path angle γ (relative)",
                          c["relative_fpa_rad"] * DEG_PER_RAD, "--", "tab:orange")], []),
        "gload": ("Axial load factor", "axial acceleration [g]",
                  [Series("axial_acceleration_g", "thrust, drag, lift along the body axis / g0",
                          c["axial_acceleration_g"], color="tab:blue")],
                  [("max_axial_acceleration_g", g_limit, f"limit {g_limit:.4g} g")]
                  if math.isfinite(g_limit) else []),
        "downrange": ("Downrange distance", "downrange [km]",
                      [Series("downrange_km", "from the launch point", c["downrange_m"] / 1000.0,
                              color="tab:blue")], []),
    }
    return [(name,) + spec[name] for name in names]


def write_csv(path, source, meta, units, time, panels, alpha_applies, events, peaks):
    columns = [("time_s", time)]
    for _, _, _, series, _ in panels:
        columns += [(s.column, s.values) for s in series]
    if alpha_applies is not None:
        columns.append(("alpha_limit_applies", alpha_applies.astype(float)))
    with open(path, "w", newline="") as f:
        f.write(f"# THEO flight plot data: {source} (study {meta['study_name']}, "
                f"engine {meta['engine_version']}), units {units}\n")
        for _, _, _, _, lines in panels:
            for name, value, _ in lines:
                f.write(f"# limit {name} = {value!r}\n")
        for name, value in events:
            f.write(f"# event {name} = {value!r}\n")
        for name, (t, value) in peaks.items():
            f.write(f"# peak {name} = {value!r} at time_s = {t!r}\n")
        writer = csv.writer(f, lineterminator="\n")
        writer.writerow([name for name, _ in columns])
        for i in range(len(time)):
            writer.writerow([repr(float(values[i])) for _, values in columns])


# Peaks recorded in /flight/result, marked on their panels: (value, time, label).
PEAKS = {
    "q": ("max_dynamic_pressure_pa", "max_dynamic_pressure_time_s", "max q"),
    "alpha": ("max_alpha_rad", "max_alpha_time_s", "max |α| below ceiling"),
    "qalpha": ("max_q_alpha_pa_rad", "max_q_alpha_time_s", "max q·|α|"),
    "gload": ("max_axial_acceleration_g", "max_axial_acceleration_time_s", "peak"),
}


def signed_at(time, values, t_peak):
    """Sign of the plotted series at t_peak: of the sample nearest in time (at an event instant, of
    the larger of the two rows before and after), so a peak of |alpha| is drawn on the curve."""
    gap = np.abs(time - t_peak)
    nearest = np.flatnonzero(gap <= gap.min() + 1e-9)
    value = values[nearest[np.argmax(np.abs(values[nearest]))]]
    return -1.0 if value < 0 else 1.0


def peak_value(name, result, series, time):
    """A recorded peak in the panel's units (the result's value, scaled like the series). The
    alpha peak is of |alpha| while the panel plots signed alpha: it takes alpha's sign there."""
    raw = result.get(PEAKS[name][0], math.nan)
    if name == "q":
        return raw * series[0].scale
    if name == "gload":
        return raw
    if name == "alpha":
        t_peak = result.get(PEAKS[name][1], math.nan)
        sign = signed_at(time, series[0].values, t_peak) if math.isfinite(t_peak) else 1.0
        return sign * raw * DEG_PER_RAD
    return raw * DEG_PER_RAD * series[0].scale


def draw(path, meta, status, target, result, units, time, panels, spans, events):
    n = len(panels)
    ncols = 2 if n >= 3 else 1
    nrows = math.ceil(n / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(6.0 * ncols, 2.8 * nrows + 0.8), dpi=100,
                             sharex=True, squeeze=False)
    flags = {"q": "dynamic_pressure_ok", "alpha": "alpha_ok", "qalpha": "q_alpha_ok"}
    if lines_of_gload_limit(panels):
        flags["gload"] = "axial_acceleration_ok"
    for k, (name, title, ylabel, series, lines) in enumerate(panels):
        ax = axes[k // ncols][k % ncols]
        if name == "alpha":
            for i, (t0, t1) in enumerate(spans):
                ax.axvspan(t0, t1, color="tab:red", alpha=0.07, lw=0,
                           label="α limit applies" if i == 0 else None)
        for s in series:
            ax.plot(time, s.values, s.style, color=s.color, lw=1.4, label=s.label)
        for line_name, value, label in lines:
            if name == "alpha":
                for i, (t0, t1) in enumerate(spans):
                    for sign in (1.0, -1.0):
                        ax.hlines(sign * value, t0, t1, colors="tab:red", linestyles="--", lw=1.2,
                                  label=label if (i == 0 and sign > 0) else None)
            else:
                ax.axhline(value, color="tab:red", ls="--", lw=1.2, label=label)
        for event_name, t in events:
            _, color, style = event_style(event_name)
            ax.axvline(t, color=color, ls=style, lw=0.9, alpha=0.8, gid=event_name)
        if name in PEAKS:
            value_key, time_key, label = PEAKS[name]
            t_peak, value = result.get(time_key, math.nan), peak_value(name, result, series, time)
            if math.isfinite(t_peak) and math.isfinite(value):
                ax.plot([t_peak], [value], "o", color="tab:red", ms=5,
                        label=f"{label} {abs(value):.4g} at {t_peak:.1f} s")
        if name in flags and flags[name] in result:
            ok = result[flags[name]] != 0.0
            ax.set_title(f"{title} — {'within limit' if ok else 'LIMIT EXCEEDED'}", fontsize=10,
                         color="black" if ok else "tab:red")
        else:
            ax.set_title(title, fontsize=10)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.4)
        ax.legend(fontsize=8, loc="best")
    for k in range(n, nrows * ncols):
        axes[k // ncols][k % ncols].set_visible(False)
    for col in range(ncols):
        for row in range(nrows - 1, -1, -1):
            if row * ncols + col < n:
                axes[row][col].set_xlabel("time since ignition [s]")
                axes[row][col].tick_params(labelbottom=True)
                break
    # One legend entry per kind of event, with its instants (a flight has many pitch events).
    kinds = {}
    for event_name, t in events:
        kinds.setdefault(event_style(event_name), []).append(t)
    handles = [plt.Line2D([], [], color=color, ls=style, lw=0.9) for _, color, style in kinds]
    labels = [f"{label} " + ", ".join(f"{t:.1f}" for t in times) + " s"
              for (label, _, _), times in kinds.items()]
    if handles:
        ncol = min(len(handles), 3)
        fig.legend(handles, labels, loc="lower center", ncol=ncol, fontsize=8, frameon=False)
    fig.suptitle(f"THEO flight: {meta['study_name']} — {status}, target {target}, burnout "
                 f"{result.get('altitude_m', float('nan')) / 1000.0:.1f} km, "
                 f"{result.get('inertial_speed_m_s', float('nan')):.0f} m/s inertial "
                 f"(units: {units}; theo {meta['engine_version']})", fontsize=11)
    legend_rows = math.ceil(len(handles) / 3) if handles else 0
    fig.tight_layout(rect=(0.0, 0.25 * legend_rows / fig.get_figheight() + (0.01 if handles else 0.0), 1.0, 0.97))
    fig.savefig(path, dpi=100)
    return fig


def lines_of_gload_limit(panels):
    """The axial load factor panel is drawn with a limit (the study set one)."""
    return any(name == "gload" and lines for name, _, _, _, lines in panels)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("flight")
    parser.add_argument("--group", default="flight")
    parser.add_argument("--png")
    parser.add_argument("--csv")
    parser.add_argument("--panels", default=",".join(PANELS))
    parser.add_argument("--units", choices=["si", "thesis"], default="si")
    args = parser.parse_args(argv)
    names = [p for p in args.panels.split(",") if p]
    for p in names:
        if p not in PANELS:
            fail(f"--panels: unknown panel '{p}' (choose from {','.join(PANELS)})")
    if len(set(names)) != len(names) or not names:
        fail("--panels: give each panel once")
    if not args.png and not args.csv:
        fail("nothing to do: give --png and/or --csv")

    c, result, status, target, meta, limits = read_flight(args.flight, args.group)
    time = c["time_s"]
    panels = build_panels(names, c, args.units, limits)
    alpha_applies = None
    spans = []
    if "alpha" in names:
        alpha_applies = c["altitude_m"] < limits["angle_of_attack_ceiling_m"]
        spans = below_ceiling_spans(time, c["altitude_m"], limits["angle_of_attack_ceiling_m"])
    events = event_instants(time, c["events"])
    if args.csv:
        peaks = {}
        for name, _, _, series, _ in panels:
            if name in PEAKS:
                t, value = result.get(PEAKS[name][1], math.nan), peak_value(name, result, series, time)
                if math.isfinite(t) and math.isfinite(value):
                    peaks[series[0].column] = (t, value)
        write_csv(args.csv, args.flight, meta, args.units, time, panels, alpha_applies, events,
                  peaks)
    if args.png:
        draw(args.png, meta, status, target, result, args.units, time, panels, spans, events)


if __name__ == "__main__":
    main(sys.argv[1:])
