#pragma once
/// Where a sweep writes its results file, and the rules that keep it safe (the in-place part of
/// io/files/atomic_output.hpp's rule: a sweep file is written live, for SWMR readers and --resume).
///
///   - The target is locked (WriteLock) for the whole run: a second `theo sweep` (--resume,
///     --overwrite) or `theo filter` on it is refused, naming the holder.
///   - A new sweep writes the target itself, live. `--overwrite` of an existing file writes the
///     side file "<stem>.theo-partial<ext>" instead: the old results stay at the target until the
///     new sweep is complete.
///   - `--resume` continues the side file if there is one, else the target.
///   - Completion (end_utc, completed = 1, wall_time_s, /filter, /top) is written to a copy of the
///     live file beside the target, which is then renamed onto it (io/results/sweep_filter_output.hpp);
///     the side file is removed last. So `completed = 1` exists only together with /filter and
///     /top, and a file at the target is never half-updated.
///
/// Every state a kill leaves is recovered by `--resume`: rows are committed in index order (the
/// rest is dropped), a live file with every row but no completion is completed, a stale copy
/// beside the target is replaced, a side file left after the rename is completed again.
#include <filesystem>
#include <vector>

#include "engine/models/mission.hpp"
#include "engine/sweep/sweep_filter.hpp"
#include "io/files/atomic_output.hpp"

namespace theo {

class SweepOutput {
 public:
  /// Checks and locks `target` (`inputs`: files the sweep reads, e.g. the study), applies the
  /// exists / --resume / --overwrite rules; throws ConfigError.
  SweepOutput(std::filesystem::path target, bool resume, bool overwrite, std::vector<std::filesystem::path> inputs);

  const std::filesystem::path& target() const { return target_; }
  /// The file the SWMR writer creates or resumes: the target, or the side file.
  const std::filesystem::path& live_path() const { return live_; }
  /// Writes the completed results file (see above) after the writer has finished; returns the
  /// post-filter selection.
  FilterSelection complete(const SuccessTolerances& tol, double wall_time_s);

  /// The side file of an --overwrite run: "<stem>.theo-partial<ext>" beside `target`.
  static std::filesystem::path side_path(const std::filesystem::path& target);

 private:
  std::filesystem::path target_, live_;
  WriteLock lock_;
};

}  // namespace theo
