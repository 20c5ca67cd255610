/// `theo intersect`: intersection curves of the burnout altitude, inertial speed and inertial
/// flight-path angle surfaces with their target planes, and candidate solutions where all three
/// meet (thesis §6.1.3, Figs. 6.4, 7.4), per value of a group-by axis (e.g. pitch start time).
///
///   theo intersect results.h5 --x AXIS --y AXIS [--group-by AXIS] [--fix AXIS=VALUE,...]
///                  [--altitude-tol F] [--velocity-tol F] [--fpa-tol-deg DEG]
///                  [--csv curves.csv] [--candidates cands.csv] [--plot out.png]
///
/// Per group and quantity: a localized total-degree-4 polynomial fit (engine/analysis/
/// poly_surface.hpp: the nodes within `ring` grid steps of an edge where value - target changes
/// sign, ring grown until >= 30 points), its zero set traced inside the fitted data cells
/// (engine/analysis/intersection_curves.hpp), and candidates: local minima of the normalized miss
/// of the three fits where every condition is within tolerance. Failed / non-finite / absent
/// cases are excluded and listed; curves stop at them.
///
/// CSV of curves: group,quantity,curve,x,y (a closed curve repeats its first point at the end).
/// CSV of candidates: group,x,y,altitude_m,inertial_speed_m_s,inertial_fpa_deg,altitude_ratio,
/// speed_ratio,fpa_ratio,normalized_miss (ratio = predicted miss / tolerance; the values are the
/// plane's mean target + the predicted miss). Fits and curves are of the misses value - target of
/// each case (the circular-speed target varies slightly from case to case with burnout latitude).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/number_text.hpp"
#include "engine/analysis/intersection_curves.hpp"
#include "engine/analysis/poly_surface.hpp"
#include "engine/core/config_error.hpp"
#include "engine/core/units.hpp"
#include "theo/version.hpp"
#include "io/files/atomic_output.hpp"
#include "tools/cli/cli_outputs.hpp"
#include "tools/cli/cli_commands.hpp"
#include "tools/cli/cli_format.hpp"
#include "tools/cli/cmd_intersect.hpp"
#include "tools/cli/cli_python_plot.hpp"
#include "tools/cli/cli_sweep_plane.hpp"
#include "tools/cli/cli_tolerance_options.hpp"
#include "tools/cli/cli_validators.hpp"

namespace theo::cli {
namespace {

using namespace theo::analysis;

/// Thesis §6.1.3: the localized fits reach R² >= 0.987; lower values are flagged.
constexpr double kThesisMinimumR2 = 0.987;


const char* const kQuantity[3] = {"altitude_m", "inertial_speed_m_s", "inertial_fpa_deg"};

struct QuantityResult {
  LocalFit fit;
  CellMask allowed;
  std::vector<Polyline> curves;
  std::size_t curve_points = 0;
};

struct GroupResult {
  std::string label;  ///< group value text ("" without --group-by)
  Plane plane;
  std::array<QuantityResult, 3> q;
  CandidateSearch search;
};

/// Six significant digits for tables (the CSV keeps every digit).
}  // namespace

int run_intersect(const IntersectOptions& o) {
  CommandOutputs outputs(o.overwrite, {o.plane.file});
  AtomicOutput* curves_out = outputs.claim(o.csv_path, "--csv");
  AtomicOutput* cands_out = outputs.claim(o.candidates_path, "--candidates");
  AtomicOutput* plot_out = outputs.claim(o.plot_path, "--plot");
  const SweepPlaneFile file = read_sweep_plane_file(o.plane.file);
  const auto [x, y] = resolve_plane_axes(file, o.plane.x, o.plane.y);
  std::vector<std::size_t> free_axes{x, y};
  std::optional<std::size_t> group;
  if (!o.group_by.empty()) {
    group = resolve_axis(file, o.group_by, "--group-by");
    if (*group == x || *group == y) throw ConfigError("--group-by " + o.group_by + " is already --x or --y");
    free_axes.push_back(*group);
  }
  std::vector<std::size_t> fixed_at = resolve_fixes(file, o.plane.fixes, free_axes);
  const FileAxis& ax = file.axes[x];
  const FileAxis& ay = file.axes[y];

  SuccessTolerances tol = file.tolerances;
  std::string tol_source = file.tolerance_source;
  if (o.tolerances.any()) tol_source += ", overridden on the command line";
  tol = o.tolerances.applied_to(tol);
  const double fpa_tol_deg = tol.flight_path_angle_rad * units::kDegPerRad;

  std::vector<GroupResult> groups;
  const std::size_t group_count = group ? file.axes[*group].values.size() : 1;
  for (std::size_t gi = 0; gi < group_count; ++gi) {
    GroupResult r;
    if (group) {
      fixed_at[*group] = gi;
      r.label = number_text(file.axes[*group].values[gi]);
    }
    r.plane = extract_plane(file, x, y, fixed_at);
    const Plane& p = r.plane;
    // Fitted and traced: the misses value - (the node's own target), so the targets are 0.
    const GridField* fields[3] = {&p.altitude_miss_m, &p.speed_miss_m_s, &p.fpa_deg};
    const double targets[3] = {0.0, 0.0, 0.0};
    const double tolerances[3] = {tol.altitude_fraction * p.target_altitude_m,
                                  tol.velocity_fraction * p.target_speed_m_s, fpa_tol_deg};
    const int refine = default_refinement(p.altitude_m.nx(), p.altitude_m.ny());
    const CellMask data = cells_with_data(p.altitude_m);
    for (int q = 0; q < 3; ++q) {
      QuantityResult& qr = r.q[q];
      qr.fit = fit_near_crossing(*fields[q], targets[q]);
      if (!qr.fit.fit.ok) {
        qr.allowed.assign(data.size(), 0);
        continue;
      }
      qr.allowed = cells_and(data, cells_of_nodes(qr.fit.used, fields[q]->nx(), fields[q]->ny()));
      qr.curves = trace_zero_set(qr.fit.fit.surface, targets[q], fields[q]->x, fields[q]->y, qr.allowed, refine);
      for (const auto& c : qr.curves) qr.curve_points += c.points.size();
    }
    if (r.q[0].fit.fit.ok && r.q[1].fit.fit.ok && r.q[2].fit.fit.ok) {
      std::array<Condition, 3> conditions;
      for (int q = 0; q < 3; ++q) {
        conditions[q] = Condition{&r.q[q].fit.fit.surface, targets[q], tolerances[q], &r.q[q].allowed};
      }
      r.search = find_candidates(conditions, p.altitude_m.x, p.altitude_m.y, refine);
    }
    groups.push_back(std::move(r));
  }

  // Report.
  if (group) fixed_at[*group] = SIZE_MAX;
  const Plane& first = groups.front().plane;
  std::printf("Intersection curves of %s\n  x = %s (%zu values), y = %s (%zu values)\n  fixed: %s\n",
              o.plane.file.c_str(), axis_label(ax).c_str(), ax.values.size(), axis_label(ay).c_str(),
              ay.values.size(), describe_fixed(file, fixed_at).c_str());
  if (group) std::printf("  groups: %s\n", axis_label(file.axes[*group]).c_str());
  std::printf("  targets: altitude %s m +- %s m (%s %%), inertial speed %s m/s +- %s m/s (%s %%), "
              "inertial FPA 0 deg +- %s deg\n  tolerances: %s\n"
              "  (fits and curves are of value - target per case; the case targets span altitude %s .. %s m,\n"
              "  speed %s .. %s m/s; candidate values below are the mean target + the fitted miss)\n",
              number_text(first.target_altitude_m).c_str(),
              number_text(tol.altitude_fraction * first.target_altitude_m).c_str(),
              number_text(100 * tol.altitude_fraction).c_str(), fixed_text(first.target_speed_m_s, 3).c_str(),
              fixed_text(tol.velocity_fraction * first.target_speed_m_s, 3).c_str(),
              number_text(100 * tol.velocity_fraction).c_str(), number_text(fpa_tol_deg).c_str(),
              tol_source.c_str(), fixed_text(first.target_altitude_min_m, 1).c_str(),
              fixed_text(first.target_altitude_max_m, 1).c_str(), fixed_text(first.target_speed_min_m_s, 3).c_str(),
              fixed_text(first.target_speed_max_m_s, 3).c_str());
  std::printf("  fits: total degree 4 (15 terms), localized to the nodes within `ring` grid steps of a\n"
              "  target crossing (ring grown until >= 30 points); curves traced in fitted data cells only\n");
  std::vector<std::string> low_r2;
  std::size_t total_candidates = 0;
  for (const GroupResult& r : groups) {
    const Plane& p = r.plane;
    std::printf("\n%s%s%s: %zu nodes, %zu missing (%zu failed, %zu non-finite, %zu not in file)\n",
                group ? "group " : "plane", group ? (file.axes[*group].name + " = ").c_str() : "",
                r.label.c_str(), p.status.size(), p.missing.size(), p.failed, p.non_finite, p.absent);
    Table t;
    t.row("  quantity", "R2", "points", "ring", "crossing_edges", "curves", "curve_points", "note");
    for (int q = 0; q < 3; ++q) {
      const QuantityResult& qr = r.q[q];
      std::string note;
      if (!qr.fit.fit.ok) {
        note = qr.fit.fit.problem;
      } else if (qr.fit.fit.r_squared < kThesisMinimumR2) {
        note = "R2 below the thesis's 0.987";
        low_r2.push_back((r.label.empty() ? "" : r.label + " ") + kQuantity[q]);
      }
      t.row(std::string("  ") + kQuantity[q], qr.fit.fit.ok ? fixed_text(qr.fit.fit.r_squared, 5) : "-",
            qr.fit.fit.ok ? std::to_string(qr.fit.fit.points) : "-",
            qr.fit.fit.ok ? std::to_string(qr.fit.ring) : "-", std::to_string(qr.fit.crossing_edges),
            std::to_string(qr.curves.size()), std::to_string(qr.curve_points), note);
    }
    t.print(std::cout);
    std::cout.flush();
    for (std::size_t k = 0; k < p.missing.size() && k < 10; ++k) {
      std::printf("  missing (%s, %s): %s\n", number_text(p.missing[k].x).c_str(),
                  number_text(p.missing[k].y).c_str(), p.missing[k].reason.c_str());
    }
    if (p.missing.size() > 10) std::printf("  ... and %zu more missing\n", p.missing.size() - 10);
    total_candidates += r.search.candidates.size();
    if (!r.search.candidates.empty()) {
      std::printf("  candidates (all three within tolerance, values predicted by the fits):\n");
      Table c;
      c.row("    x", "y", "altitude_m", "inertial_speed_m_s", "inertial_fpa_deg", "normalized_miss");
      for (const Candidate& k : r.search.candidates) {
        c.row("    " + significant_text(k.x, 6), significant_text(k.y, 6), fixed_text(p.target_altitude_m + k.predicted[0], 1),
              fixed_text(p.target_speed_m_s + k.predicted[1], 3),
              fixed_text(k.predicted[2], 4), fixed_text(k.normalized_miss, 4));
      }
      c.print(std::cout);
      std::cout.flush();
    } else if (r.search.closest) {
      const Candidate& k = *r.search.closest;
      std::printf("  no candidate; closest approach at (%s, %s): altitude %.1f m, speed %.3f m/s, FPA %.4f deg "
                  "(worst miss %.2f x tolerance)\n",
                  significant_text(k.x, 6).c_str(), significant_text(k.y, 6).c_str(), p.target_altitude_m + k.predicted[0],
                  p.target_speed_m_s + k.predicted[1],
                  k.predicted[2], k.max_ratio());
    } else {
      std::printf("  no candidate: the three fitted regions share no data cell\n");
    }
  }
  std::printf("\n%zu candidate(s) in %zu group(s)\n", total_candidates, groups.size());
  if (!low_r2.empty()) {
    std::string list;
    for (const auto& s : low_r2) list += (list.empty() ? "" : ", ") + s;
    std::printf("warning: localized fit R2 < %.3f for %s: treat those curves as rough\n", kThesisMinimumR2,
                list.c_str());
  }

  // Outputs.
  const std::string header = "# written by theo " + std::string(kEngineVersion) + " from " + o.plane.file +
                             "\n# x: " + axis_label(ax) + "\n# y: " + axis_label(ay) + "\n# group: " +
                             (group ? axis_label(file.axes[*group]) : std::string("(none)")) +
                             "\n# fixed: " + describe_fixed(file, fixed_at) + "\n";
  // The plot reads the CSVs: the requested outputs, or scratch files beside the plot.
  const bool plot = plot_out != nullptr;
  const std::string scratch_base = plot ? plot_out->temp_path().string() : std::string();
  const ScratchFile curves_scratch(plot && !curves_out ? scratch_base + ".curves.csv" : "");
  const ScratchFile cands_scratch(plot && !cands_out ? scratch_base + ".candidates.csv" : "");
  const ScratchFile missing_scratch(plot ? scratch_base + ".missing.csv" : "");
  const std::string curves_path = curves_out ? curves_out->temp_path().string() : curves_scratch.path().string();
  const std::string cands_path = cands_out ? cands_out->temp_path().string() : cands_scratch.path().string();
  if (!curves_path.empty()) {
    std::string csv = "# Intersection curves (zero sets of the localized fits minus their targets)\n" + header +
                      "group,quantity,curve,x,y\n";
    for (const GroupResult& r : groups) {
      for (int q = 0; q < 3; ++q) {
        for (std::size_t id = 0; id < r.q[q].curves.size(); ++id) {
          const Polyline& line = r.q[q].curves[id];
          const std::string prefix = r.label + "," + kQuantity[q] + "," + std::to_string(id) + ",";
          for (const PlanePoint& pt : line.points) csv += prefix + number_text(pt.x) + "," + number_text(pt.y) + "\n";
          if (line.closed && !line.points.empty()) {
            csv += prefix + number_text(line.points[0].x) + "," + number_text(line.points[0].y) + "\n";
          }
        }
      }
    }
    write_text_file(curves_path, csv, curves_out ? "--csv '" + o.csv_path + "'" : "--plot '" + o.plot_path + "'");
  }
  if (!cands_path.empty()) {
    std::string csv = "# Candidate solutions: all three fitted burnout conditions within tolerance\n" + header +
                      "group,x,y,altitude_m,inertial_speed_m_s,inertial_fpa_deg,altitude_ratio,speed_ratio,"
                      "fpa_ratio,normalized_miss\n";
    for (const GroupResult& r : groups) {
      for (const Candidate& k : r.search.candidates) {
        csv += r.label + "," + number_text(k.x) + "," + number_text(k.y);
        const double base[3] = {r.plane.target_altitude_m, r.plane.target_speed_m_s, 0.0};
        for (int q = 0; q < 3; ++q) csv += "," + number_text(base[q] + k.predicted[q]);
        for (double v : k.ratio) csv += "," + number_text(v);
        csv += "," + number_text(k.normalized_miss) + "\n";
      }
    }
    write_text_file(cands_path, csv,
                        cands_out ? "--candidates '" + o.candidates_path + "'" : "--plot '" + o.plot_path + "'");
  }
  if (plot) {
    const std::string missing_path = missing_scratch.path().string();
    std::string csv = "group,x,y,reason\n";
    for (const GroupResult& r : groups) {
      for (const MissingNode& m : r.plane.missing) {
        csv += r.label + "," + number_text(m.x) + "," + number_text(m.y) + "," + m.reason + "\n";
      }
    }
    write_text_file(missing_path, csv, "--plot '" + o.plot_path + "'");
    // "--option=value": a value starting with '-' (a negative number) is not taken for an option.
    const auto range = [](const std::vector<double>& v) { return number_text(v.front()) + "," + number_text(v.back()); };
    run_plot_script("plot_intersections.py",
                    {curves_path, cands_path, missing_path, plot_out->temp_path().string(), "--x-label=" + axis_label(ax),
                     "--y-label=" + axis_label(ay),
                     "--group-label=" + (group ? axis_label(file.axes[*group]) : std::string()),
                     "--x-range=" + range(first.altitude_m.x), "--y-range=" + range(first.altitude_m.y),
                     "--title=" + describe_fixed(file, fixed_at)});
  }
  outputs.commit_all();
  return std::cout ? 0 : 1;
}

}  // namespace theo::cli
