#pragma once
/// Writes the post-filter of a sweep file into its /filter group (replacing an older one) and
/// re-flies the top cases with full time histories into /top:
///   /filter            attributes: the tolerances used (altitude_fraction, velocity_fraction,
///                      flight_path_angle_deg, partial_fpa_min_deg, partial_fpa_max_deg), counts
///   /filter/successful_index, partial_index, successful_within_limits_index   (int64 rows)
///   /filter/successful/<column>    copies of the successful rows (every /cases column)
///   /top/best_miss, /top/min_glow  a `theo fly` group each (history + result) with attribute
///                                  case_index; absent when there is no such case
#include <filesystem>

#include "engine/models/mission.hpp"
#include "engine/sweep/sweep_filter.hpp"

namespace theo {

/// Filters `path` (a closed, finished or interrupted sweep file) with `tol`, writes /filter and
/// /top, and returns the selection.
FilterSelection write_sweep_filter(const std::filesystem::path& path, const SuccessTolerances& tol);

}  // namespace theo
