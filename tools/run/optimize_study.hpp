#pragma once
/// Running an optimize study (`theo optimize`) as a library call: the study's [optimize] table
/// (io/study/optimize_spec.hpp) on this process's threads or a run's ranks (TaskRanks), written
/// to one results file (io/results/optimize_file.hpp) by the rule of io/files/atomic_output.hpp.
///
/// With a global search ([optimize] global), the seeds below fill the first population of each
/// island's search (a task of its own, one per island and integer combination), and each search's
/// best point seeds a local run instead; the searches are recorded as runs too.
/// Seeds (the first that applies): `study_seed` (the study's own values), `seeds_file` (its best
/// `top` cases), the study's [optimize.seed_sweep] (flown first, its best `top` cases), the study's
/// values. The seed sweep's blocks of cases and the runs (one per seed) are independent tasks,
/// spread over the ranks or run in parallel here; each gradient's finite-difference flights are
/// pieces of their run, flown by ranks without a run of their own. SIGINT / SIGTERM: no task
/// starts, running optimizations stop at their next trajectory, the file is written with those
/// runs "interrupted" (not when the seed sweep was cut short: then nothing).
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "io/results/optimize_file.hpp"
#include "io/study/optimize_spec.hpp"
#include "io/study/study.hpp"
#include "tools/run/task_ranks.hpp"

namespace theo::run {

/// What the command line asks of one optimization.
struct OptimizeRequest {
  std::string study, output, seeds_file;
  std::vector<std::string> sets;      ///< --set overrides
  std::size_t top = 0;                ///< seeds per integer combination; 0: the study's optimize.seeds
  bool study_seed = false, overwrite = false;
  int threads = 0;                    ///< oneTBB threads (per rank); 0: all cores
  double spread_min_s = kDefaultMinSpread_s;  ///< TaskRanks::share's min_spread_s
  std::optional<std::uint64_t> seed;  ///< --seed: the global searches' streams (else optimize.seed)
  std::string options_given;          ///< the command as given, recorded in the file
};

/// What an optimization answered (rank 0, or the one process).
struct OptimizeSummary {
  Study study;
  OptimizeSpec spec;
  OptimizationRecord record;
  /// The base configuration of the best run's integer combination (its limits and tolerances
  /// judge the answer); the study's when no run reached burnout.
  FlightConfig best_base;
  int threads = 1;
  int ranks = 1;
  bool interrupted = false;  ///< some run was cut short: it is recorded "interrupted"
};

/// Runs `request` on `tasks` (LocalTasks for one process). Rank 0 writes request.output and returns
/// the summary, every other rank does what rank 0 hands out and returns nothing; `exit_code` is 0,
/// 130 (interrupted) or 2 (rank 0 failed on bad input, a follower's view). Notes on what is being
/// done go to `out` (the problem, the seed sweep); the study's warnings and each run's end as it
/// happens to `progress`.
/// Nothing is written when the seed sweep was cut short (no summary, exit_code 130). Throws
/// ConfigError for bad input.
std::optional<OptimizeSummary> run_optimize_study(const OptimizeRequest& request, TaskRanks& tasks,
                                                  std::ostream& out, std::ostream& progress, int& exit_code);

/// The text of an integer combination: "vehicle.boosters.count = 4, ...".
std::string combination_text(const OptimizeSpec& spec, const std::vector<double>& values);

}  // namespace theo::run
