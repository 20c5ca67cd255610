#pragma once
/// `theo fly --from FILE`: which flight of a results file to fly again, each exactly as the file
/// flew it (the re-flown burnout record equals the file's bit for bit):
///   a sweep file          --case N (row N of /cases) or --top NAME (the case /top/NAME holds:
///                         best_miss, min_glow; io/results/sweep_filter_output.hpp)
///   an optimization file  its best design (/best), or --run K (run K's final design, /runs row K)
/// Parsed in `theo` (tools/cli/cmd_fly.cpp); read in the file-commands module, with HDF5.
#include <string>

#include "io/study/study.hpp"

namespace theo::cli {

struct FlyFrom {
  std::string file;
  long long case_index = -1;  ///< --case N; -1: not given
  std::string top;            ///< --top NAME; empty: not given
  long long run = -1;         ///< --run K; -1: the best design
};

/// The study `from.file` recorded, its configuration at the flight `from` names. ConfigError naming
/// the file and what was expected when the file is neither a sweep nor an optimization file, or
/// the choice does not fit it (--case / --top for an optimization, --run for a sweep, a run or
/// case it does not have, no best design).
Study study_to_fly(const FlyFrom& from);

}  // namespace theo::cli
