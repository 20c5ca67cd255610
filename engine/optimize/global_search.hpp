#pragma once
/// Global search over an NlpProblem's box (pagmo2, ESA's library, underneath), one file per method
/// behind this interface: `cmaes` (CMA-ES, Hansen's covariance-matrix adaptation with restarts of
/// doubling population, IPOP: Auger & Hansen 2005) and `sade` (self-adaptive differential evolution,
/// jDE: Brest et al. 2006). Launcher design uses them because gradients through a shooting
/// trajectory are unreliable far from the optimum (Collange et al., Astrium/INRIA); here they find
/// the basin and SLSQP polishes the point onto the targets (tools/run/optimize_study.cpp).
///
/// Both methods are unconstrained, so the search minimizes the exact L1 penalty merit
///   m(x) = f(x) + penalty * (sum_i max(0, |h_i| - equality_tolerance) + sum_j max(0, g_j)),
/// which has the constrained minimum as its own for a penalty above the largest Lagrange
/// multiplier (the problem's units make 1 a meaningful change: 10 is ample). A search is one
/// stream of pseudo-random numbers from its seed and evaluates points one at a time, so its
/// result depends on the seed alone: the same for any thread or MPI rank count.
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/field_violation.hpp"
#include "engine/optimize/nlp_problem.hpp"
#include "engine/optimize/nlp_solver.hpp"

namespace theo {

struct GlobalSearchOptions {
  std::string algorithm = "none";      ///< one of global_search_algorithms(); "none": local runs only
  std::size_t max_evaluations = 3000;  ///< trajectories per search (island), its restarts included
  std::size_t islands = 2;             ///< independent searches per integer combination
  std::uint64_t seed = 1;              ///< the first of every search's random stream (--seed)
  double penalty = 10.0;               ///< weight of the violation in the merit
  /// Raised by SIGINT / SIGTERM (null: never): the search ends `Interrupted` with its best so far.
  const std::atomic<bool>* stop = nullptr;

  static constexpr ValueRange kMaxEvaluations{20.0, 1e9, true, true};
  static constexpr ValueRange kIslands{1.0, 1000.0, true, true};
  static constexpr ValueRange kPenalty = ranges::kPositive;
  /// The first field outside its range: algorithm (not one of global_search_algorithms(); value
  /// NaN), max_evaluations, islands, penalty; or none.
  std::optional<FieldViolation> violation() const;
};

/// The accepted values of GlobalSearchOptions::algorithm ("none" first).
std::vector<std::string> global_search_algorithms();

/// The merit m(x) above of values `v`; +infinity where the model gives none.
double penalty_merit(const NlpValues& v, double equality_tolerance, double inequality_tolerance, double penalty);

class GlobalSearch {
 public:
  virtual ~GlobalSearch() = default;
  /// Searches the box of `problem` with the random stream `stream_seed`, the first population
  /// holding `starts` (x units, clamped into the box; e.g. a seed sweep's best cases) and random
  /// points. The summary's x is the lowest-merit point flown; termination `Searched` (budget
  /// spent) or `Interrupted`; history one entry per generation (its best point so far).
  virtual NlpSummary search(const NlpProblem& problem, const std::vector<std::vector<double>>& starts,
                            std::uint64_t stream_seed) const = 0;
};

/// The search for options.algorithm (not "none"; options checked first).
std::unique_ptr<GlobalSearch> make_global_search(const GlobalSearchOptions& options, const NlpOptions& local);

/// The seed of search `island` of integer combination `combination` under `seed` (SplitMix64 of
/// the three): distinct, well-mixed streams whatever the numbers.
std::uint64_t search_stream_seed(std::uint64_t seed, std::uint64_t combination, std::uint64_t island);

}  // namespace theo
