#include "engine/optimize/pagmo_driver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

namespace theo {

namespace {

/// Generations without a lower merit after which a run restarts (it has settled in its basin).
constexpr std::size_t kStallGenerations = 10;
/// A merit lower by less than this, relative, is no improvement.
constexpr double kImprovement = 1e-9;

/// Thrown inside the fitness when the budget is spent or the stop flag is raised: the search
/// ends with what it has recorded.
struct SearchEnds {};

/// Every evaluation of one search, in order, and its best point.
struct Recorder {
  const NlpProblem* problem = nullptr;
  const GlobalSearchOptions* options = nullptr;
  double inequality_tolerance = 0.0;
  std::vector<NlpEvaluation> evaluated;
  std::vector<double> merits;     ///< aligned with evaluated
  std::size_t iteration = 0;      ///< the history entry the evaluations now made belong to
  std::size_t best = 0;           ///< index of the lowest merit (valid once evaluated is not empty)
  bool interrupted = false;

  std::vector<double> x_of(const pagmo::vector_double& u) const {
    std::vector<double> x(u.size());
    for (std::size_t i = 0; i < u.size(); ++i) {
      x[i] = std::clamp(problem->lower[i] + u[i] * (problem->upper[i] - problem->lower[i]), problem->lower[i],
                        problem->upper[i]);
    }
    return x;
  }

  double merit_at(const pagmo::vector_double& u) {
    if (options->stop && options->stop->load()) {
      interrupted = true;
      throw SearchEnds{};
    }
    if (evaluated.size() >= options->max_evaluations) throw SearchEnds{};
    NlpEvaluation e{iteration, false, x_of(u), {}};
    e.values = problem->evaluate(e.x);
    const double merit = penalty_merit(e.values, problem->equality_tolerance, inequality_tolerance, options->penalty);
    if (evaluated.empty() || merit < merits[best]) best = evaluated.size();
    evaluated.push_back(std::move(e));
    merits.push_back(merit);
    // pagmo ranks individuals by fitness; an undefined point is worse than every defined one.
    return std::isfinite(merit) ? merit : std::numeric_limits<double>::max();
  }
};

/// The problem as pagmo sees it: the unit box, the merit as the one fitness value.
struct UnitBoxProblem {
  std::shared_ptr<Recorder> recorder;
  std::size_t dimension = 0;
  pagmo::vector_double fitness(const pagmo::vector_double& u) const { return {recorder->merit_at(u)}; }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dimension, 0.0), pagmo::vector_double(dimension, 1.0)};
  }
  std::string get_name() const { return "THEO design problem (unit box, penalty merit)"; }
};

/// A 32-bit seed for restart `restart` of the stream (pagmo's seeds are unsigned).
unsigned restart_seed(std::uint64_t stream_seed, std::size_t restart) {
  return static_cast<unsigned>(search_stream_seed(stream_seed, restart, 0) >> 32);
}

/// `x` (x units) in the unit box, clamped into it.
pagmo::vector_double unit_point(const NlpProblem& p, const std::vector<double>& x) {
  pagmo::vector_double u(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    u[i] = std::clamp((x[i] - p.lower[i]) / (p.upper[i] - p.lower[i]), 0.0, 1.0);
  }
  return u;
}

NlpSummary search_with_pagmo(const PagmoMethod& method, const NlpProblem& problem, const GlobalSearchOptions& options,
                             const NlpOptions& local, const std::vector<std::vector<double>>& starts,
                             std::uint64_t stream_seed) {
  auto recorder = std::make_shared<Recorder>();
  recorder->problem = &problem;
  recorder->options = &options;
  recorder->inequality_tolerance = local.inequality_tolerance;
  const std::size_t n = problem.lower.size();
  const pagmo::problem prob{UnitBoxProblem{recorder, n}};
  NlpSummary s;
  std::vector<std::size_t> populations;
  const auto record_generation = [&] {
    const NlpEvaluation& b = recorder->evaluated[recorder->best];
    s.history.push_back({b.x, b.values.objective,
                         constraint_violation(b.values, problem.equality_tolerance, local.inequality_tolerance),
                         b.values.defined});
    recorder->iteration = s.history.size();
  };
  try {
    for (std::size_t restart = 0;; ++restart) {
      const std::size_t size = method.first_population(n) << std::min<std::size_t>(restart, 20);
      // A run needs its population and one generation of the budget left.
      if (recorder->evaluated.size() + 2 * size > options.max_evaluations) break;
      populations.push_back(size);
      const unsigned seed = restart_seed(stream_seed, restart);
      const std::size_t given = restart == 0 ? std::min(starts.size(), size) : 0;
      pagmo::population pop(prob, size - given, seed);
      for (std::size_t k = 0; k < given; ++k) pop.push_back(unit_point(problem, starts[k]));
      record_generation();
      pagmo::algorithm algo = method.one_generation(seed);
      double run_best = recorder->merits[recorder->best];
      for (std::size_t stalled = 0; stalled < kStallGenerations;) {
        if (recorder->evaluated.size() + size > options.max_evaluations) break;
        const std::size_t before = recorder->evaluated.size();
        pop = algo.evolve(pop);
        if (recorder->evaluated.size() == before) break;  // the method's own tolerance ended its run
        record_generation();
        const double now = pop.get_f()[pop.best_idx()][0];
        stalled = now < run_best - kImprovement * std::abs(run_best) ? 0 : stalled + 1;
        run_best = std::min(run_best, now);
      }
    }
  } catch (const SearchEnds&) {
    if (!recorder->evaluated.empty()) record_generation();
  }
  s.evaluated = std::move(recorder->evaluated);
  s.evaluations = s.evaluated.size();
  std::string sizes;
  for (std::size_t p : populations) sizes += (sizes.empty() ? "" : ", ") + std::to_string(p);
  s.termination = recorder->interrupted ? NlpTermination::Interrupted : NlpTermination::Searched;
  s.message = std::string(method.name) + ": " + std::to_string(populations.size()) + " run(s) of population " +
              (sizes.empty() ? "none" : sizes) + ", " + std::to_string(s.evaluations) + " trajectories" +
              (recorder->interrupted ? ", interrupted" : "");
  if (s.evaluated.empty()) {
    s.x = starts.empty() ? std::vector<double>(problem.lower) : starts.front();
    s.values.defined = false;
    s.violation = std::numeric_limits<double>::infinity();
    return s;
  }
  const NlpEvaluation& best = s.evaluated[recorder->best];
  s.x = best.x;
  s.values = best.values;
  s.violation = constraint_violation(best.values, problem.equality_tolerance, local.inequality_tolerance);
  s.feasible = s.violation <= 0.0;
  return s;
}

class PagmoSearch final : public GlobalSearch {
 public:
  PagmoSearch(const PagmoMethod& method, GlobalSearchOptions options, NlpOptions local)
      : method_(method), options_(std::move(options)), local_(std::move(local)) {}
  NlpSummary search(const NlpProblem& problem, const std::vector<std::vector<double>>& starts,
                    std::uint64_t stream_seed) const override {
    return search_with_pagmo(method_, problem, options_, local_, starts, stream_seed);
  }

 private:
  const PagmoMethod& method_;
  GlobalSearchOptions options_;
  NlpOptions local_;
};

}  // namespace

std::unique_ptr<GlobalSearch> make_pagmo_search(const PagmoMethod& method, const GlobalSearchOptions& options,
                                                const NlpOptions& local) {
  return std::make_unique<PagmoSearch>(method, options, local);
}

}  // namespace theo
