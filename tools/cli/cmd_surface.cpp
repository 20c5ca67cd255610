/// `theo surface`: burnout altitude, inertial speed and inertial flight-path angle over a plane of
/// two sweep variables, each with its target plane (thesis §6.1.2, Figs. 5.4, 6.1-6.3).
///
///   theo surface results.h5 --x AXIS --y AXIS [--fix AXIS=VALUE,...] [--csv out.csv] [--plot out.png]
///
/// Every axis other than --x / --y must be fixed to one of its values (an axis with a single value
/// needs no --fix). stdout: the plane, each quantity's range against its target, whether and where
/// (grid edges) it crosses the target, the localized quartic fit's R², and every missing node.
/// --csv: long format x,y,altitude_m,inertial_speed_m_s,inertial_fpa_deg,status, one row per
/// grid node (values as in the file, failed cases too, with their status; a node with no row in
/// the file has empty values and status). --plot: tools/plot/plot_surface.py draws burnout
/// (status 0) nodes only.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/number_text.hpp"
#include "engine/analysis/poly_surface.hpp"
#include "engine/core/config_error.hpp"
#include "theo/version.hpp"
#include "io/files/atomic_output.hpp"
#include "tools/cli/cli_outputs.hpp"
#include "tools/cli/cli_commands.hpp"
#include "tools/cli/cli_format.hpp"
#include "tools/cli/cli_python_plot.hpp"
#include "tools/cli/cli_sweep_plane.hpp"
#include "tools/cli/cmd_surface.hpp"

namespace theo::cli {
namespace {


std::string cell(double v) { return std::isfinite(v) ? number_text(v) : ""; }

void print_missing(const Plane& p, std::size_t limit) {
  if (p.missing.empty()) return;
  std::printf("Missing nodes (excluded from fits and curves, never interpolated):\n");
  for (std::size_t k = 0; k < p.missing.size() && k < limit; ++k) {
    std::printf("  (%s, %s): %s\n", number_text(p.missing[k].x).c_str(), number_text(p.missing[k].y).c_str(),
                p.missing[k].reason.c_str());
  }
  if (p.missing.size() > limit) std::printf("  ... and %zu more\n", p.missing.size() - limit);
}

}  // namespace

int run_surface(const SurfaceOptions& o) {
  CommandOutputs outputs(o.overwrite, {o.plane.file});
  AtomicOutput* csv_out = outputs.claim(o.csv_path, "--csv");
  AtomicOutput* plot_out = outputs.claim(o.plot_path, "--plot");
  const SweepPlaneFile file = read_sweep_plane_file(o.plane.file);
  const auto [x, y] = resolve_plane_axes(file, o.plane.x, o.plane.y);
  const std::vector<std::size_t> fixed_at = resolve_fixes(file, o.plane.fixes, {x, y});
  const Plane p = extract_plane(file, x, y, fixed_at);
  const FileAxis& ax = file.axes[x];
  const FileAxis& ay = file.axes[y];
  const std::size_t nodes = p.status.size();

  std::printf("Burnout surfaces of %s\n  x = %s (%zu values), y = %s (%zu values)\n  fixed: %s\n",
              o.plane.file.c_str(), axis_label(ax).c_str(), ax.values.size(), axis_label(ay).c_str(),
              ay.values.size(), describe_fixed(file, fixed_at).c_str());
  std::printf("  nodes: %zu, burnout data: %zu, missing: %zu (%zu failed, %zu non-finite, %zu not in file)\n",
              nodes, nodes - p.missing.size(), p.missing.size(), p.failed, p.non_finite, p.absent);
  Table t;
  t.row("quantity", "target", "min", "max", "crossing_edges", "local_fit_R2", "fit_points");
  const struct {
    const char* name;
    const analysis::GridField* field;
    double target;
    int digits;
    const analysis::GridField* miss;
  } quantities[] = {{"altitude_m", &p.altitude_m, p.target_altitude_m, 1, &p.altitude_miss_m},
                    {"inertial_speed_m_s", &p.speed_m_s, p.target_speed_m_s, 3, &p.speed_miss_m_s},
                    {"inertial_fpa_deg", &p.fpa_deg, 0.0, 4, &p.fpa_deg}};
  for (const auto& q : quantities) {
    double lo = INFINITY, hi = -INFINITY;
    for (double v : q.field->z) {
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    }
    const analysis::LocalFit fit = analysis::fit_near_crossing(*q.miss, 0.0);  // value - own target
    t.row(q.name, fixed_text(q.target, q.digits), fixed_text(lo, q.digits), fixed_text(hi, q.digits),
          std::to_string(fit.crossing_edges), fit.fit.ok ? fixed_text(fit.fit.r_squared, 5) : std::string("-"),
          fit.fit.ok ? std::to_string(fit.fit.points) : std::string("-"));
  }
  t.print(std::cout);
  std::cout.flush();
  std::printf("  (target: mean over the plane's cases, which span altitude %s .. %s m, speed %s .. %s m/s;\n"
              "  crossings and fits use each case's value - its own target)\n",
              fixed_text(p.target_altitude_min_m, 1).c_str(), fixed_text(p.target_altitude_max_m, 1).c_str(),
              fixed_text(p.target_speed_min_m_s, 3).c_str(), fixed_text(p.target_speed_max_m_s, 3).c_str());
  print_missing(p, 20);

  if (o.csv_path.empty() && o.plot_path.empty()) return std::cout ? 0 : 1;
  std::string csv = "# Burnout surfaces written by theo " + std::string(kEngineVersion) + " from " + o.plane.file +
                    "\n# x: " + axis_label(ax) + "\n# y: " + axis_label(ay) + "\n# fixed: " +
                    describe_fixed(file, fixed_at) + "\n# target_altitude_m=" + number_text(p.target_altitude_m) +
                    " target_speed_m_s=" + number_text(p.target_speed_m_s) + " target_fpa_deg=0\n" +
                    "x,y,altitude_m,inertial_speed_m_s,inertial_fpa_deg,status\n";
  const std::size_t nx = p.altitude_m.nx();
  for (std::size_t node = 0; node < nodes; ++node) {
    csv += number_text(p.altitude_m.x[node % nx]) + "," + number_text(p.altitude_m.y[node / nx]) + "," +
           cell(p.raw_altitude_m[node]) + "," + cell(p.raw_speed_m_s[node]) + "," + cell(p.raw_fpa_deg[node]) +
           "," + (p.status[node] == -1 ? std::string() : std::to_string(p.status[node])) + "\n";
  }
  // The plot reads the CSV: the --csv output, or a scratch file beside the plot.
  const ScratchFile scratch(csv_out ? std::filesystem::path() : std::filesystem::path(plot_out->temp_path().string() + ".csv"));
  const std::filesystem::path path = csv_out ? csv_out->temp_path() : scratch.path();
  write_text_file(path, csv, csv_out ? "--csv '" + o.csv_path + "'" : "--plot '" + o.plot_path + "'");
  if (plot_out) {
    // "--option=value": a value starting with '-' (a negative number) is not taken for an option.
    run_plot_script("plot_surface.py",
                    {path.string(), plot_out->temp_path().string(), "--x-label=" + axis_label(ax), "--y-label=" + axis_label(ay),
                     "--title=" + describe_fixed(file, fixed_at),
                     "--target-altitude=" + number_text(p.target_altitude_m),
                     "--target-speed=" + number_text(p.target_speed_m_s)});
  }
  outputs.commit_all();
  return std::cout ? 0 : 1;
}


}  // namespace theo::cli
