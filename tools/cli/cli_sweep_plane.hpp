#pragma once
/// A plane of a sweep results file (io/results/sweep_file.hpp) for `theo surface` and `theo intersect`:
/// two free axes (x, y), every other axis fixed to one of its values (by --fix AXIS=VALUE, or
/// implicitly when it has a single value), and optionally one group-by axis that varies too.
///
/// Only the columns needed are read (the axes' /grid values, and from /cases: case_index, status,
/// altitude_m, inertial_speed_m_s, inertial_fpa_rad, target_altitude_m, target_speed_m_s), so a
/// sweep that is still running or was interrupted can be inspected: its committed rows are the
/// prefix every column has, and grid nodes without a row are reported as "not in file".
/// Cases are placed on the grid by case_index (grid-index order, first axis outermost).
#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "engine/analysis/poly_surface.hpp"
#include "engine/models/mission.hpp"

namespace theo::cli {

struct FileAxis {
  std::string name;   ///< study key path as written in [sweep.axes]
  std::string units;
  std::vector<double> values;
};

struct SweepPlaneFile {
  std::filesystem::path path;
  std::vector<FileAxis> axes;  ///< in file (grid) order
  std::size_t case_count = 0;  ///< product of the axis sizes
  // Per row of /cases (all the same length):
  std::vector<double> case_index, status, altitude_m, speed_m_s, fpa_rad, target_altitude_m,
      target_speed_m_s;
  SuccessTolerances tolerances;     ///< from the recorded study, else thesis defaults
  std::string tolerance_source;     ///< where `tolerances` came from, for the report
};

/// Reads `path`; ConfigError (exit 2) when it is not a sweep file or lacks a needed column.
SweepPlaneFile read_sweep_plane_file(const std::filesystem::path& path);

/// Index of the axis called `name` (exact key, else a unique dotted suffix such as
/// "primary.duration_s" or "duration_s"); ConfigError listing the axes otherwise.
std::size_t resolve_axis(const SweepPlaneFile& file, const std::string& name, const std::string& option);

/// The free axes --x `x` and --y `y` (resolve_axis each); ConfigError when they are the same axis.
std::pair<std::size_t, std::size_t> resolve_plane_axes(const SweepPlaneFile& file, const std::string& x,
                                                       const std::string& y);

/// Index of `value` among `axis.values` (relative tolerance 1e-9 of the axis span); ConfigError
/// listing the available values otherwise.
std::size_t resolve_value(const FileAxis& axis, double value, const std::string& option);

/// Value index of every axis: free axes (x, y, group) get SIZE_MAX; each other axis the index of
/// its --fix value, or 0 when it has a single value. ConfigError when an axis is fixed twice, a
/// free axis is fixed, an unknown axis or value is given, or a multi-valued axis is left unfixed.
std::vector<std::size_t> resolve_fixes(const SweepPlaneFile& file, const std::vector<std::string>& fixes,
                                       const std::vector<std::size_t>& free_axes);

/// A grid node without usable data.
struct MissingNode {
  double x = 0.0, y = 0.0;
  std::string reason;  ///< "not in file", "status 2 (ground_impact)", "non-finite result"
};

struct Plane {
  analysis::GridField altitude_m, speed_m_s, fpa_deg;  ///< NaN where a node is missing
  /// value - the node's own target (target_altitude_m, target_speed_m_s of its row): the circular
  /// speed at the target altitude differs slightly from case to case (it depends on the burnout
  /// latitude through the ellipsoid), so curves are traced on the misses, not on value - constant.
  analysis::GridField altitude_miss_m, speed_miss_m_s;
  std::vector<int> status;         ///< per node; -1 = no row in the file
  std::vector<double> raw_altitude_m, raw_speed_m_s, raw_fpa_deg;  ///< as in the file (failed too)
  std::vector<MissingNode> missing;
  std::size_t failed = 0, non_finite = 0, absent = 0;
  /// Mean and range of the nodes' targets (for reports, target planes and tolerance widths).
  double target_altitude_m = 0.0, target_speed_m_s = 0.0;
  double target_altitude_min_m = 0.0, target_altitude_max_m = 0.0;
  double target_speed_min_m_s = 0.0, target_speed_max_m_s = 0.0;
};

/// The plane of axes (x, y) at the value indices `fixed` (size = axes; x and y ignored).
/// ConfigError when no node of the plane records a target, or the targets vary by more than 1 %
/// over the plane (a swept target altitude: fix that axis).
Plane extract_plane(const SweepPlaneFile& file, std::size_t x, std::size_t y,
                    const std::vector<std::size_t>& fixed);

/// "name = value units" for each fixed multi- or single-valued axis, for report headers.
std::string describe_fixed(const SweepPlaneFile& file, const std::vector<std::size_t>& fixed);

/// "name [units]".
std::string axis_label(const FileAxis& axis);

}  // namespace theo::cli
