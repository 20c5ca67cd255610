#pragma once
/// Gradient-based NLP solvers over NlpProblem (NLopt underneath), one file per method behind
/// this interface: `slsqp` (sequential least squares QP, Kraft 1988: equality and inequality
/// constraints directly) and `auglag` (augmented Lagrangian, Birgin & Martinez, with MMA
/// subproblems: constraints as penalties). Gradients are forward differences in the unit box, the
/// n neighbours of a point evaluated as one batch (NlpProblem::evaluate_batch: in parallel with
/// oneTBB, or spread over MPI ranks); the result is identical for any thread and rank count.
#include <atomic>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/field_violation.hpp"
#include "engine/optimize/nlp_problem.hpp"

namespace theo {

struct NlpOptions {
  std::string algorithm = "slsqp";     ///< one of nlp_algorithms()
  std::size_t max_evaluations = 3000;  ///< problem evaluations (trajectories) per solve, gradients included
  /// Stop when a step moves every unit-box coordinate by less than this. (No objective-change
  /// test: it ended runs that had not moved toward feasibility, and means nothing for f = 0.)
  double x_tolerance = 1e-7;
  /// Forward-difference step in unit-box coordinates: large against the model's integration noise
  /// (relative tolerance 1e-8 moves burnout by millimetres), small against its curvature.
  double gradient_step = 1e-5;
  /// An inequality constraint counts as met up to g <= this.
  double inequality_tolerance = 1e-6;
  /// Raised by SIGINT / SIGTERM (null: never): no new evaluation starts, the solve ends
  /// `Interrupted` with what it has (evaluations already started are finished).
  const std::atomic<bool>* stop = nullptr;
  static constexpr ValueRange kMaxEvaluations = ranges::kCount;
  static constexpr ValueRange kXTolerance = ranges::kFractionOpen;
  static constexpr ValueRange kGradientStep{0.0, 0.5, true, true};
  static constexpr ValueRange kInequalityTolerance = ranges::kFractionOpen;
  /// The first field outside its range: algorithm (not one of nlp_algorithms(); value NaN),
  /// max_evaluations, x_tolerance, gradient_step, inequality_tolerance; or none.
  std::optional<FieldViolation> violation() const;
  /// Throws ConfigError naming the field, its value and the constraint.
  void validate() const;
};

/// The accepted values of NlpOptions::algorithm.
std::vector<std::string> nlp_algorithms();

/// Why a solve stopped.
enum class NlpTermination {
  Converged,        ///< the method's stopping test held at a feasible point
  Infeasible,       ///< the method stopped (converged or stalled) without a feasible point
  EvaluationLimit,  ///< max_evaluations spent
  SeedUndefined,    ///< the model gives no values at the starting point
  Failure,          ///< the method gave up (roundoff, invalid step); message says why
  Interrupted,      ///< NlpOptions::stop was raised: the best point so far (the seed if none was flown)
  Searched,         ///< a global search spent its budget: its best point seeds a local run
};
const char* to_string(NlpTermination t);

/// One problem evaluation, in the order the solver asked for it.
struct NlpEvaluation {
  std::size_t iteration = 0;  ///< index of the solver call (iterate or line-search trial) it belongs to
  bool gradient = false;      ///< a finite-difference neighbour rather than the iterate itself
  std::vector<double> x;
  NlpValues values;
};

/// One solver call: a trial point of the method (iterate or line-search step).
struct NlpIterate {
  std::vector<double> x;
  double objective = 0.0;
  double violation = 0.0;  ///< constraint_violation of the point
  bool defined = true;
};

/// Why and where a solve stopped (ceres's Solver::Summary).
struct NlpSummary {
  NlpTermination termination = NlpTermination::Failure;
  std::string message;      ///< the method's own stop reason, in words
  std::vector<double> x;    ///< best point: lightest feasible, else the closest miss
  NlpValues values;         ///< at x
  bool feasible = false;
  double violation = 0.0;   ///< constraint_violation at x
  std::size_t evaluations = 0;  ///< problem evaluations, gradients included
  std::vector<NlpIterate> history;      ///< every solver call in order
  std::vector<NlpEvaluation> evaluated; ///< every evaluation in order
};

class NlpSolver {
 public:
  virtual ~NlpSolver() = default;
  /// Solves from x0 (clamped into the box). Never throws for the problem's outcome.
  virtual NlpSummary solve(const NlpProblem& problem, const std::vector<double>& x0) const = 0;
};

/// The solver for options.algorithm (options validated first).
std::unique_ptr<NlpSolver> make_nlp_solver(const NlpOptions& options);

}  // namespace theo
