/// The NLP solvers on a problem with a known optimum: the propellant split of a two-stage vehicle
/// that reaches a velocity budget with the least lift-off mass. Its exact optimum is the Lagrange
/// solution of thesis §6.2.1 (engine/analysis/optimal_staging, what `theo stage` prints), so each
/// method must land on it. Every method of the interface runs the same cases.
#include <catch2/catch.hpp>
#include <atomic>
#include <cmath>

#include "engine/analysis/optimal_staging.hpp"
#include "engine/core/config_error.hpp"
#include "engine/optimize/global_search.hpp"
#include "engine/optimize/nlp_solver.hpp"

namespace {

using theo::analysis::SerialStage;

/// Thesis Table 6.1 example: payload 60 t, Isp 300 s / 448 s (g0 = 9.81), inert fractions 6 % / 8 %.
constexpr double kG0 = 9.81;
const std::vector<SerialStage> kStages{{300.0 * kG0, 0.06}, {448.0 * kG0, 0.08}};
constexpr double kPayloadKg = 60000.0;
constexpr double kBudgetMS = 10300.0;
/// The budget is met to 1e-4 of 1e-3 of itself (1 mm/s).
constexpr double kBudgetScale = 1e-3 * kBudgetMS;
constexpr double kBudgetTolerance = 1e-4;

/// Stage ideal ΔV [m/s] of propellant masses x = (m_p1, m_p2) [kg] on top of the payload.
double delta_v(std::span<const double> x) {
  double above = kPayloadKg, dv = 0.0;
  for (std::size_t s = kStages.size(); s-- > 0;) {
    const double inert = kStages[s].inert_fraction * x[s] / (1.0 - kStages[s].inert_fraction);
    const double m0 = above + x[s] + inert;
    dv += kStages[s].exhaust_velocity_m_s * std::log(m0 / (m0 - x[s]));
    above = m0;
  }
  return dv;
}

double glow(std::span<const double> x) {
  double m = kPayloadKg;
  for (std::size_t s = 0; s < kStages.size(); ++s) m += x[s] / (1.0 - kStages[s].inert_fraction);
  return m;
}

theo::NlpProblem staging_problem() {
  theo::NlpProblem p;
  p.lower = {1e4, 1e4};
  p.upper = {5e6, 2e6};
  p.equality_count = 1;
  p.equality_tolerance = kBudgetTolerance;
  p.evaluate = [](std::span<const double> x) {
    theo::NlpValues v;
    v.objective = glow(x) / 1e6;
    v.equality = {(delta_v(x) - kBudgetMS) / kBudgetScale};
    return v;
  };
  return p;
}

}  // namespace

TEST_CASE("every NLP method finds the Lagrange staging optimum of thesis §6.2.1", "[optimize]") {
  const auto exact = theo::analysis::optimal_staging({kStages, kBudgetMS, kPayloadKg});
  for (const std::string& algorithm : theo::nlp_algorithms()) {
    for (const std::vector<double>& x0 : {std::vector<double>{1.0e6, 5.0e5}, std::vector<double>{3.0e6, 1.5e5}}) {
      SECTION(algorithm + " from " + std::to_string(x0[0]) + ", " + std::to_string(x0[1])) {
        theo::NlpOptions options;
        options.algorithm = algorithm;
        options.max_evaluations = 20000;
        const theo::NlpProblem problem = staging_problem();
        const theo::NlpSummary s = theo::make_nlp_solver(options)->solve(problem, x0);
        INFO(theo::to_string(s.termination) << ": " << s.message << ", " << s.evaluations << " evaluations");
        REQUIRE(s.termination == theo::NlpTermination::Converged);
        REQUIRE(s.feasible);
        CHECK(std::abs(delta_v(s.x) - kBudgetMS) <= kBudgetTolerance * kBudgetScale * (1 + 1e-9));
        // The Lagrange optimum is flat in GLOW (first order), so GLOW agrees far closer than the
        // split: 1e-6 of GLOW, 1e-3 of each stage's propellant.
        CHECK(glow(s.x) == Approx(exact.glow_kg).epsilon(1e-6));
        CHECK(s.x[0] == Approx(exact.stages[0].propellant_kg).epsilon(1e-3));
        CHECK(s.x[1] == Approx(exact.stages[1].propellant_kg).epsilon(1e-3));
      }
    }
  }
}

TEST_CASE("NLP solver options are validated with the field, value and constraint", "[optimize]") {
  theo::NlpOptions o;
  o.algorithm = "newton";
  CHECK_THROWS_WITH(o.validate(), "algorithm = \"newton\": expected one of slsqp, auglag");
  o = {};
  o.gradient_step = 0.0;
  CHECK_THROWS_WITH(o.validate(), "gradient_step = 0: must be in (0, 0.5)");
}

TEST_CASE("an undefined seed is reported as such, not as a design", "[optimize]") {
  theo::NlpProblem p = staging_problem();
  p.evaluate = [](std::span<const double>) { return theo::NlpValues{false, 0.0, {}, {}}; };
  const theo::NlpSummary s = theo::make_nlp_solver({})->solve(p, {1e6, 5e5});
  CHECK(s.termination == theo::NlpTermination::SeedUndefined);
  CHECK_FALSE(s.feasible);
}

TEST_CASE("every NLP method stops at its next evaluation when interrupted, keeping what it flew", "[optimize]") {
  for (const std::string& algorithm : theo::nlp_algorithms()) {
    SECTION(algorithm) {
      std::atomic<bool> stop{true};
      theo::NlpOptions options;
      options.algorithm = algorithm;
      options.stop = &stop;
      theo::NlpProblem problem = staging_problem();
      // Raised before the solve: nothing flown, the (clamped) seed is the answer.
      const theo::NlpSummary none = theo::make_nlp_solver(options)->solve(problem, {6e6, 5e5});
      CHECK(none.termination == theo::NlpTermination::Interrupted);
      CHECK(none.evaluations == 0);
      CHECK(none.x == std::vector<double>{5e6, 5e5});
      CHECK_FALSE(none.values.defined);
      CHECK_FALSE(none.feasible);

      // Raised by the 10th evaluation: the evaluations already started (at most the rest of one
      // finite-difference gradient, n = 2) are finished and recorded, then the solve ends; what it
      // flew is the start of the uninterrupted solve, evaluation for evaluation.
      const theo::NlpSummary full = theo::make_nlp_solver({.algorithm = algorithm})->solve(problem, {1e6, 5e5});
      stop = false;
      std::atomic<int> calls{0};
      const auto evaluate = problem.evaluate;
      problem.evaluate = [&](std::span<const double> x) {
        if (++calls >= 10) stop = true;
        return evaluate(x);
      };
      const theo::NlpSummary cut = theo::make_nlp_solver(options)->solve(problem, {1e6, 5e5});
      CHECK(cut.termination == theo::NlpTermination::Interrupted);
      CHECK(cut.evaluations == std::size_t(calls.load()));
      CHECK(cut.evaluations >= 10);
      CHECK(cut.evaluations <= 12);
      REQUIRE(full.evaluations > cut.evaluations);
      for (std::size_t i = 0; i < cut.evaluated.size(); ++i) CHECK(cut.evaluated[i].x == full.evaluated[i].x);
      CHECK(cut.values.defined);  // the best point of the flown iterates
    }
  }
}

TEST_CASE("every NLP method hands each gradient's neighbours to evaluate_batch, with the same result bit for bit",
          "[optimize]") {
  for (const std::string& algorithm : theo::nlp_algorithms()) {
    SECTION(algorithm) {
      theo::NlpOptions options;
      options.algorithm = algorithm;
      options.max_evaluations = 20000;
      const theo::NlpProblem plain = staging_problem();
      theo::NlpProblem batched = staging_problem();
      std::size_t batches = 0, points = 0;
      // Evaluated last to first, as a farm of ranks may complete them: the values go by index.
      batched.evaluate_batch = [&](const std::vector<std::vector<double>>& xs) {
        ++batches;
        points += xs.size();
        std::vector<theo::NlpValues> v(xs.size());
        for (std::size_t k = xs.size(); k-- > 0;) v[k] = batched.evaluate(xs[k]);
        return v;
      };
      const theo::NlpSummary a = theo::make_nlp_solver(options)->solve(plain, {1.0e6, 5.0e5});
      const theo::NlpSummary b = theo::make_nlp_solver(options)->solve(batched, {1.0e6, 5.0e5});
      REQUIRE(a.evaluated.size() == b.evaluated.size());
      std::size_t gradient_points = 0;
      for (std::size_t e = 0; e < a.evaluated.size(); ++e) {
        CHECK(a.evaluated[e].x == b.evaluated[e].x);  // exact: the same bits
        CHECK(a.evaluated[e].values.objective == b.evaluated[e].values.objective);
        CHECK(a.evaluated[e].values.equality == b.evaluated[e].values.equality);
        gradient_points += b.evaluated[e].gradient;
      }
      CHECK(a.x == b.x);
      // No neighbour is undefined on this problem: one batch of n = 2 per gradient, each recorded.
      CHECK(points == gradient_points);
      CHECK(points == 2 * batches);
      CHECK(batches > 0);
    }
  }
}

TEST_CASE("every global search, polished by SLSQP, finds the Lagrange staging optimum from no start", "[optimize][global]") {
  const auto exact = theo::analysis::optimal_staging({kStages, kBudgetMS, kPayloadKg});
  const theo::NlpProblem problem = staging_problem();
  for (const std::string& algorithm : theo::global_search_algorithms()) {
    if (algorithm == "none") continue;
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      SECTION(algorithm + " seed " + std::to_string(seed)) {
        theo::GlobalSearchOptions options;
        options.algorithm = algorithm;
        options.max_evaluations = 2000;
        const theo::NlpSummary global = theo::make_global_search(options, {})->search(problem, {}, seed);
        INFO(global.message);
        CHECK(global.termination == theo::NlpTermination::Searched);
        CHECK(global.evaluations <= options.max_evaluations);
        CHECK(global.evaluated.size() == global.evaluations);
        // The search improves on its first population (its first history entry) and ends in the
        // optimum's basin, which the polish then lands on exactly.
        REQUIRE(global.history.size() >= 2);
        const auto merit = [&](const theo::NlpIterate& it) { return it.objective + options.penalty * it.violation; };
        CHECK(merit(global.history.back()) < merit(global.history.front()));
        const theo::NlpSummary polished = theo::make_nlp_solver({})->solve(problem, global.x);
        REQUIRE(polished.feasible);
        CHECK(glow(polished.x) == Approx(exact.glow_kg).epsilon(1e-6));
      }
    }
  }
}

TEST_CASE("a global search is its seed's: the same seed flies the same points, another seed others", "[optimize][global]") {
  const theo::NlpProblem problem = staging_problem();
  for (const std::string& algorithm : {std::string("cmaes"), std::string("sade")}) {
    theo::GlobalSearchOptions options;
    options.algorithm = algorithm;
    options.max_evaluations = 300;
    const auto search = theo::make_global_search(options, {});
    const std::vector<std::vector<double>> starts{{1.0e6, 5.0e5}};
    const theo::NlpSummary a = search->search(problem, starts, 7), b = search->search(problem, starts, 7);
    const theo::NlpSummary c = search->search(problem, starts, 8);
    REQUIRE(a.evaluated.size() == b.evaluated.size());
    for (std::size_t i = 0; i < a.evaluated.size(); ++i) CHECK(a.evaluated[i].x == b.evaluated[i].x);
    CHECK(a.x == b.x);
    CHECK(a.evaluated.back().x != c.evaluated.back().x);
    // The start is in the first population, exactly.
    bool started = false;
    for (const auto& e : a.evaluated) started = started || e.x == starts[0];
    CHECK(started);
  }
  CHECK(theo::search_stream_seed(1, 0, 0) != theo::search_stream_seed(1, 0, 1));
  CHECK(theo::search_stream_seed(1, 0, 1) != theo::search_stream_seed(1, 1, 0));
}

TEST_CASE("a global search stops at its next evaluation when interrupted and keeps its best", "[optimize][global]") {
  std::atomic<bool> stop{false};
  theo::GlobalSearchOptions options;
  options.algorithm = "cmaes";
  options.stop = &stop;
  theo::NlpProblem problem = staging_problem();
  const auto evaluate = problem.evaluate;
  int calls = 0;
  problem.evaluate = [&](std::span<const double> x) {
    if (++calls >= 50) stop = true;
    return evaluate(x);
  };
  const theo::NlpSummary s = theo::make_global_search(options, {})->search(problem, {}, 1);
  CHECK(s.termination == theo::NlpTermination::Interrupted);
  CHECK(s.evaluations == 50);
  CHECK(s.values.defined);
  theo::GlobalSearchOptions bad;
  bad.algorithm = "annealing";
  CHECK_THROWS_WITH(theo::make_global_search(bad, {}), Catch::Contains("global: must be one of \"none\", \"cmaes\", \"sade\""));
}
