#include "tools/cli/cli_sweep_plane.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "engine/core/number_text.hpp"
#include "engine/core/config_error.hpp"
#include "engine/flight/flight_result.hpp"
#include "engine/core/units.hpp"
#include "io/hdf5/hdf5.hpp"
#include "io/results/results_file.hpp"
#include "io/results/sweep_file.hpp"

namespace theo::cli {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string list_values(const FileAxis& axis) {
  std::string out;
  for (double v : axis.values) out += (out.empty() ? "" : ", ") + number_text(v);
  return out;
}

std::string list_axes(const SweepPlaneFile& file) {
  std::string out;
  for (const FileAxis& a : file.axes) out += (out.empty() ? "" : ", ") + a.name;
  return out;
}

std::vector<double> read_column(const hdf5::Group& cases, const std::string& name,
                                const std::filesystem::path& path) {
  if (!cases.contains(name)) {
    throw ConfigError(path.string() + ": /cases/" + name + " missing (not a THEO sweep results file?)");
  }
  return hdf5::Dataset::open(cases, name).read<double>();
}

std::string status_text(int status) {
  if (status >= 0 && status <= 6) {
    return "status " + std::to_string(status) + " (" +
           std::string(to_string(static_cast<FlightStatus>(status))) + ")";
  }
  return "status " + std::to_string(status);
}

struct TargetRange {
  double mean, lo, hi;
};

/// Mean and range of a target column over the plane, or ConfigError.
TargetRange plane_target(const std::vector<double>& values, const std::string& what) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, sum = 0.0;
  std::size_t n = 0;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    sum += v;
    ++n;
  }
  if (n == 0) throw ConfigError("no case of the plane records " + what);
  if (hi - lo > 0.01 * std::max(std::abs(hi), std::abs(lo))) {
    throw ConfigError(what + " varies by more than 1 % over the plane (" + number_text(lo) + " .. " +
                      number_text(hi) + "): fix the axis that changes it");
  }
  return {sum / double(n), lo, hi};
}

}  // namespace

std::string axis_label(const FileAxis& axis) {
  return axis.units.empty() || axis.units == "1" ? axis.name : axis.name + " [" + axis.units + "]";
}

SweepPlaneFile read_sweep_plane_file(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw ConfigError(path.string() + ": no such file");
  const hdf5::File f = hdf5::File::open(path, hdf5::FileMode::read_only);
  SweepPlaneFile out;
  out.path = path;
  if (!f.has_attribute("grid") || !f.contains("grid") || !f.contains("cases")) {
    throw ConfigError(path.string() + ": not a THEO sweep results file (no grid attribute, /grid or /cases)");
  }
  std::istringstream is(f.attribute<std::string>("grid"));
  const hdf5::Group grid = hdf5::Group::open(f, "grid");
  std::string line;
  out.case_count = 1;
  while (std::getline(is, line)) {
    if (line.empty()) continue;
    FileAxis a;
    const std::size_t bracket = line.find(" [");
    const std::size_t colon = line.rfind("]:");
    if (bracket == std::string::npos || colon == std::string::npos || colon < bracket) {
      throw ConfigError(path.string() + ": grid attribute line '" + line + "' is not 'name [units]: values'");
    }
    a.name = line.substr(0, bracket);
    a.units = line.substr(bracket + 2, colon - bracket - 2);
    if (!grid.contains(a.name)) throw ConfigError(path.string() + ": /grid/" + a.name + " missing");
    a.values = hdf5::Dataset::open(grid, a.name).read<double>();
    if (a.values.empty()) throw ConfigError(path.string() + ": /grid/" + a.name + " is empty");
    out.case_count *= a.values.size();
    out.axes.push_back(std::move(a));
  }
  if (out.axes.empty()) throw ConfigError(path.string() + ": the grid has no axes");
  const hdf5::Group cases = hdf5::Group::open(f, "cases");
  out.case_index = read_column(cases, "case_index", path);
  out.status = read_column(cases, "status", path);
  out.altitude_m = read_column(cases, "altitude_m", path);
  out.speed_m_s = read_column(cases, "inertial_speed_m_s", path);
  out.fpa_rad = read_column(cases, "inertial_fpa_rad", path);
  out.target_altitude_m = read_column(cases, "target_altitude_m", path);
  out.target_speed_m_s = read_column(cases, "target_speed_m_s", path);
  std::size_t rows = SIZE_MAX;
  for (auto* c : {&out.case_index, &out.status, &out.altitude_m, &out.speed_m_s, &out.fpa_rad,
                  &out.target_altitude_m, &out.target_speed_m_s}) {
    rows = std::min(rows, c->size());
  }
  for (auto* c : {&out.case_index, &out.status, &out.altitude_m, &out.speed_m_s, &out.fpa_rad,
                  &out.target_altitude_m, &out.target_speed_m_s}) {
    c->resize(rows);
  }
  out.tolerance_source = "thesis defaults (the file records no study)";
  if (f.has_attribute("study_text") && f.has_attribute("study_file") && f.has_attribute("overrides")) {
    try {
      out.tolerances = recorded_study(f).flight.tolerances;
      out.tolerance_source = "the study recorded in the file";
    } catch (const std::exception& e) {
      out.tolerance_source = std::string("thesis defaults (the recorded study could not be rebuilt: ") +
                             e.what() + ")";
    }
  }
  return out;
}

std::size_t resolve_axis(const SweepPlaneFile& file, const std::string& name, const std::string& option) {
  for (std::size_t k = 0; k < file.axes.size(); ++k) {
    if (file.axes[k].name == name) return k;
  }
  std::vector<std::size_t> matches;
  for (std::size_t k = 0; k < file.axes.size(); ++k) {
    const std::string& a = file.axes[k].name;
    if (a.size() > name.size() && a.compare(a.size() - name.size(), name.size(), name) == 0 &&
        a[a.size() - name.size() - 1] == '.') {
      matches.push_back(k);
    }
  }
  if (matches.size() == 1) return matches.front();
  throw ConfigError(option + " " + name + ": " + (matches.empty() ? "no such axis" : "ambiguous axis") +
                    " in " + file.path.string() + " (axes: " + list_axes(file) + ")");
}

std::pair<std::size_t, std::size_t> resolve_plane_axes(const SweepPlaneFile& file, const std::string& x,
                                                       const std::string& y) {
  const std::size_t ix = resolve_axis(file, x, "--x");
  const std::size_t iy = resolve_axis(file, y, "--y");
  if (ix == iy) throw ConfigError("--x and --y are the same axis " + file.axes[ix].name);
  return {ix, iy};
}

std::size_t resolve_value(const FileAxis& axis, double value, const std::string& option) {
  const auto [lo, hi] = std::minmax_element(axis.values.begin(), axis.values.end());
  const double tolerance = 1e-9 * std::max({std::abs(*hi - *lo), std::abs(*hi), std::abs(*lo), 1e-300});
  for (std::size_t k = 0; k < axis.values.size(); ++k) {
    if (std::abs(axis.values[k] - value) <= tolerance) return k;
  }
  throw ConfigError(option + " " + axis.name + "=" + number_text(value) + ": not a value of the axis (" +
                    "available: " + list_values(axis) + (axis.units.empty() ? "" : " " + axis.units) + ")");
}

std::vector<std::size_t> resolve_fixes(const SweepPlaneFile& file, const std::vector<std::string>& fixes,
                                       const std::vector<std::size_t>& free_axes) {
  std::vector<std::size_t> index(file.axes.size(), SIZE_MAX);
  std::vector<char> given(file.axes.size(), 0);
  for (const std::string& fix : fixes) {
    const std::size_t eq = fix.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == fix.size()) {
      throw ConfigError("--fix " + fix + ": expected AXIS=VALUE");
    }
    const std::size_t axis = resolve_axis(file, fix.substr(0, eq), "--fix");
    const std::string text = fix.substr(eq + 1);
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || !std::isfinite(value)) {
      throw ConfigError("--fix " + fix + ": '" + text + "' is not a finite number");
    }
    if (std::find(free_axes.begin(), free_axes.end(), axis) != free_axes.end()) {
      throw ConfigError("--fix " + fix + ": " + file.axes[axis].name +
                        " is a plotted (--x / --y / --group-by) axis and cannot be fixed");
    }
    if (given[axis]) throw ConfigError("--fix: " + file.axes[axis].name + " fixed twice");
    given[axis] = 1;
    index[axis] = resolve_value(file.axes[axis], value, "--fix");
  }
  for (std::size_t k = 0; k < file.axes.size(); ++k) {
    if (std::find(free_axes.begin(), free_axes.end(), k) != free_axes.end() || given[k]) continue;
    if (file.axes[k].values.size() == 1) {
      index[k] = 0;
      continue;
    }
    throw ConfigError("axis " + file.axes[k].name + " has " + std::to_string(file.axes[k].values.size()) +
                      " values: give --fix " + file.axes[k].name + "=VALUE (available: " +
                      list_values(file.axes[k]) + ")");
  }
  return index;
}

Plane extract_plane(const SweepPlaneFile& file, std::size_t x, std::size_t y,
                    const std::vector<std::size_t>& fixed) {
  const FileAxis& ax = file.axes[x];
  const FileAxis& ay = file.axes[y];
  const std::size_t nx = ax.values.size(), ny = ay.values.size(), n_axes = file.axes.size();
  // Strides of the grid index (first axis outermost, last fastest).
  std::vector<std::size_t> stride(n_axes, 1);
  for (std::size_t k = n_axes - 1; k-- > 0;) stride[k] = stride[k + 1] * file.axes[k + 1].values.size();
  std::size_t base = 0;
  for (std::size_t k = 0; k < n_axes; ++k) {
    if (k != x && k != y) base += fixed[k] * stride[k];
  }
  // Axis values may be in any order in the study; the plane is sorted ascending.
  const auto order = [](const std::vector<double>& v) {
    std::vector<std::size_t> o(v.size());
    for (std::size_t k = 0; k < v.size(); ++k) o[k] = k;
    std::sort(o.begin(), o.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
    return o;
  };
  const std::vector<std::size_t> ox = order(ax.values), oy = order(ay.values);
  for (std::size_t k = 1; k < nx; ++k) {
    if (!(ax.values[ox[k]] > ax.values[ox[k - 1]])) throw ConfigError("axis " + ax.name + " repeats a value");
  }
  for (std::size_t k = 1; k < ny; ++k) {
    if (!(ay.values[oy[k]] > ay.values[oy[k - 1]])) throw ConfigError("axis " + ay.name + " repeats a value");
  }
  // Row of each case index (rows are in grid order, but trust case_index).
  std::vector<std::size_t> row_of(file.case_count, SIZE_MAX);
  for (std::size_t r = 0; r < file.case_index.size(); ++r) {
    const double c = file.case_index[r];
    if (c >= 0 && c < double(file.case_count) && row_of[std::size_t(c)] == SIZE_MAX) row_of[std::size_t(c)] = r;
  }
  Plane p;
  for (analysis::GridField* g : {&p.altitude_m, &p.speed_m_s, &p.fpa_deg, &p.altitude_miss_m, &p.speed_miss_m_s}) {
    for (std::size_t i = 0; i < nx; ++i) g->x.push_back(ax.values[ox[i]]);
    for (std::size_t j = 0; j < ny; ++j) g->y.push_back(ay.values[oy[j]]);
    g->z.assign(nx * ny, kNaN);
  }
  p.status.assign(nx * ny, -1);
  p.raw_altitude_m.assign(nx * ny, kNaN);
  p.raw_speed_m_s.assign(nx * ny, kNaN);
  p.raw_fpa_deg.assign(nx * ny, kNaN);
  std::vector<double> target_h, target_v;
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i < nx; ++i) {
      const std::size_t node = j * nx + i;
      const std::size_t c = base + ox[i] * stride[x] + oy[j] * stride[y];
      const MissingNode where{ax.values[ox[i]], ay.values[oy[j]], ""};
      const std::size_t r = row_of[c];
      if (r == SIZE_MAX) {
        ++p.absent;
        p.missing.push_back({where.x, where.y, "not in file"});
        continue;
      }
      const int status = std::isfinite(file.status[r]) ? int(file.status[r]) : -2;
      p.status[node] = status;
      const double h = file.altitude_m[r], v = file.speed_m_s[r], g = file.fpa_rad[r] / units::kRadPerDeg;
      p.raw_altitude_m[node] = h;
      p.raw_speed_m_s[node] = v;
      p.raw_fpa_deg[node] = g;
      target_h.push_back(file.target_altitude_m[r]);
      target_v.push_back(file.target_speed_m_s[r]);
      if (status != 0) {
        ++p.failed;
        p.missing.push_back({where.x, where.y, status_text(status)});
        continue;
      }
      const double th = file.target_altitude_m[r], tv = file.target_speed_m_s[r];
      if (!std::isfinite(h) || !std::isfinite(v) || !std::isfinite(g) || !std::isfinite(th) || !std::isfinite(tv)) {
        ++p.non_finite;
        p.missing.push_back({where.x, where.y, "non-finite result"});
        continue;
      }
      p.altitude_m.z[node] = h;
      p.speed_m_s.z[node] = v;
      p.fpa_deg.z[node] = g;
      p.altitude_miss_m.z[node] = h - th;
      p.speed_miss_m_s.z[node] = v - tv;
    }
  }
  const TargetRange th = plane_target(target_h, "target_altitude_m");
  const TargetRange tv = plane_target(target_v, "target_speed_m_s");
  p.target_altitude_m = th.mean;
  p.target_altitude_min_m = th.lo;
  p.target_altitude_max_m = th.hi;
  p.target_speed_m_s = tv.mean;
  p.target_speed_min_m_s = tv.lo;
  p.target_speed_max_m_s = tv.hi;
  return p;
}

std::string describe_fixed(const SweepPlaneFile& file, const std::vector<std::size_t>& fixed) {
  std::string out;
  for (std::size_t k = 0; k < file.axes.size(); ++k) {
    if (fixed[k] == SIZE_MAX) continue;
    out += (out.empty() ? "" : ", ") + file.axes[k].name + " = " + number_text(file.axes[k].values[fixed[k]]) +
           (file.axes[k].units.empty() || file.axes[k].units == "1" ? "" : " " + file.axes[k].units);
  }
  return out.empty() ? "(none)" : out;
}

}  // namespace theo::cli
