#pragma once
/// What every NLopt method of this folder shares: the unit-box scaling of x, the forward-difference
/// gradients (one batch of neighbours per point, NlpProblem::evaluate_batch), the evaluation
/// budget, the record of every evaluation, the recovery from undefined points and the choice of
/// the best point.
///
/// Undefined points (a flight that never lifts off or hits the ground) are reported to the method
/// as infeasible: objective = the last defined objective + kUndefinedPenalty, every constraint
/// value = kUndefinedPenalty, gradient zero. Gradient-based line searches (SLSQP's merit function,
/// L-BFGS's) reject such a trial and back-track toward the last good iterate. A finite-difference
/// neighbour that is undefined is replaced by the neighbour on the other side (backward
/// difference); if both are undefined that partial derivative is zero.
#include <nlopt.hpp>

#include "engine/optimize/nlp_solver.hpp"

namespace theo {

/// Objective increase and constraint value reported for an undefined point (scaled units).
inline constexpr double kUndefinedPenalty = 1e3;

/// Runs `opt` (an nlopt::opt of dimension n with its algorithm, and local optimizer if any, chosen
/// by the method file) on `problem` from x0. Sets bounds, tolerances, the objective and the
/// constraints itself.
NlpSummary solve_with_nlopt(nlopt::opt& opt, const NlpProblem& problem, const NlpOptions& options,
                            const std::vector<double>& x0);

}  // namespace theo
