#pragma once
/// Writes the post-filter of a sweep file into its /filter group (replacing an older one) and
/// re-flies the top cases with full time histories into /top:
///   /filter            attributes: the tolerances used (altitude_fraction, velocity_fraction,
///                      flight_path_angle_deg, partial_fpa_min_deg, partial_fpa_max_deg), counts
///   /filter/successful_index, partial_index, successful_within_limits_index   (int64 rows)
///   /filter/successful/<column>    copies of the successful rows (every /cases column)
///   /top/best_miss, /top/min_glow  a `theo fly` group each (history + result) with attribute
///                                  case_index; absent when there is no such case
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "engine/models/mission.hpp"
#include "engine/sweep/sweep_filter.hpp"
#include "io/files/atomic_output.hpp"
#include "io/hdf5/hdf5.hpp"

namespace theo {

/// The groups of /top, in the order they are written: the case with the smallest normalized miss
/// and the lightest successful case within limits (FilterSelection::best_miss, min_glow).
inline constexpr std::array<const char*, 2> kTopCases{"best_miss", "min_glow"};

/// The HDF5 path of /top case `name` of the sweep file `file` ("top/min_glow"); ConfigError naming
/// the file when `name` is none of kTopCases or the sweep has no such case (no case reached
/// burnout; none is successful within the limits).
std::string top_group(const hdf5::File& file, const std::string& name);
/// The /cases row of /top case `name` (its case_index attribute); ConfigError as top_group.
std::uint64_t top_case_index(const hdf5::File& file, const std::string& name);

/// Filters the sweep file `source` (closed: finished, or interrupted and not killed) with `tol`
/// and returns the selection. The result goes to `target` by the atomic rule
/// (io/files/atomic_output.hpp): `source` is copied beside `target`, the copy gets /filter and /top
/// (replacing older ones) and whatever `also` writes (the completion attributes), and is renamed
/// onto `target`. A kill, a full disk or a damaged chunk at any instant leaves `source` and
/// `target` as they were, or `target` completely updated. `source` may be `target` (theo filter).
/// The caller holds `held`, the WriteLock of `target`. Costs one copy of the file (disk space
/// and time, see bench/README.md).
/// The selection of the sweep file `file` with `tol`, read in blocks (memory flat); nothing written.
FilterSelection select_sweep_cases(const hdf5::File& file, const SuccessTolerances& tol);

/// Whether the /filter of `file` was made with exactly `tol` (its recorded tolerance attributes).
bool filter_made_with(const hdf5::File& file, const SuccessTolerances& tol);

FilterSelection write_sweep_filter(const std::filesystem::path& source, const std::filesystem::path& target,
                                   const SuccessTolerances& tol, const WriteLock& held,
                                   const std::function<void(const hdf5::File&)>& also = {});

}  // namespace theo
