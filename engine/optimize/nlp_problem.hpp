#pragma once
/// A nonlinear program as the optimizers of this folder see it: minimize f(x) over the box
/// lower <= x <= upper subject to equality constraints |h_i(x)| <= equality_tolerance and
/// inequality constraints g_j(x) <= 0. The problem scales its values so that 1 is a meaningful
/// change (a design's objective relative to a reference, a miss relative to its tolerance band, a
/// limit relative to itself); the solver scales x to the unit box itself.
#include <cstddef>
#include <functional>
#include <span>
#include <vector>

namespace theo {

/// f, h and g at one point. `defined` is false where the model cannot give values (a flight that
/// never lifts off or hits the ground): the solver treats such a point as infeasible and recovers
/// (engine/optimize/nlopt_driver.hpp).
struct NlpValues {
  bool defined = true;
  double objective = 0.0;
  std::vector<double> equality;    ///< h_i(x), met when |h_i| <= equality_tolerance
  std::vector<double> inequality;  ///< g_j(x), met when g_j <= 0
};

struct NlpProblem {
  std::vector<double> lower, upper;  ///< finite box, lower < upper in every coordinate
  std::size_t equality_count = 0, inequality_count = 0;
  double equality_tolerance = 1e-2;  ///< |h_i| <= this counts as met
  /// Values at x. Called concurrently from several threads (finite-difference gradients and
  /// seeds run in parallel): must be thread-safe and depend on x alone (deterministic results).
  std::function<NlpValues(std::span<const double> x)> evaluate;
  /// Values at each point of a batch (a gradient's finite-difference neighbours), in the order of
  /// `xs`: where they are computed is the caller's business (tools/ spreads them over the MPI ranks
  /// of a run). Unset: `evaluate` at each point in parallel with oneTBB. Either way the values at a
  /// point are those `evaluate` gives there (same bits).
  std::function<std::vector<NlpValues>(const std::vector<std::vector<double>>& xs)> evaluate_batch;
};

/// How far `v` is from feasible: max(|h_i| - equality_tolerance, g_j - inequality_tolerance, 0);
/// infinite for an undefined point.
double constraint_violation(const NlpValues& v, double equality_tolerance, double inequality_tolerance);

}  // namespace theo
