#pragma once
/// The `[optimize]` table of a study file: what `theo optimize` varies, minimizes and must meet.
///
///   [optimize]
///   objective = "minimize glow_kg"        # or "maximize vehicle.payload_mass_kg", or "none" (targeting only);
///                                         # any result column or optimize variable after minimize/maximize
///   target_fraction = 0.01                # targets met within this fraction of each [tolerances] band
///   algorithm = "slsqp"                   # or "auglag" (engine/optimize/nlp_solver.hpp)
///   max_evaluations = 3000                # trajectories per seed, gradients included
///   seeds = 4                             # best K cases of the seed sweep (or --seeds file) to optimize
///   [optimize.variables]                  # any key of the design-parameter registry
///   "vehicle.stage1.propellant_mass_kg" = { min = 3.0e5, max = 9.0e5 }
///   "vehicle.boosters.count" = { values = [2, 3, 4] }   # integer keys: every combination optimized
///   [optimize.seed_sweep]                 # optional coarse sweep for seeds; axes as in [sweep.axes],
///   "pitch.primary.rate_deg_s" = { min = -0.5, max = -0.2, step = 0.05 }  # keys of continuous variables
///   [optimize.constraints]                # optional bounds on result columns (SI units)
///   perigee_altitude_m = { min = 150000.0 }
///
/// Targets (altitude, circular inertial speed, zero inertial flight-path angle) are equality
/// constraints; the study's [limits] are inequality constraints.
#include <optional>
#include <vector>

#include "engine/optimize/flight_design_problem.hpp"
#include "engine/optimize/nlp_solver.hpp"
#include "io/study/study.hpp"
#include "io/study/sweep_spec.hpp"

namespace theo {

/// An integer design variable: each value is a separate (outer-loop) combination.
struct IntegerDesignVariable {
  DesignParameter parameter;
  std::vector<double> values;
};

struct OptimizeSpec {
  FlightDesignSpec design;                     ///< objective, targets, continuous variables, bounds
  std::vector<IntegerDesignVariable> integers; ///< enumerated, first key outermost
  NlpOptions solver;
  std::size_t seeds = 4;                       ///< seeds optimized per integer combination
  std::optional<SweepSpec> seed_sweep;         ///< axes over continuous variables

  /// Number of integer combinations (1 when there are no integer variables).
  std::size_t combination_count() const;
  /// The integer values of combination `k` (first variable outermost).
  std::vector<double> combination(std::size_t k) const;
};

/// Reads the study's `[optimize]` table; throws ConfigError (file, key path, value, expectation).
OptimizeSpec read_optimize_spec(const Study& study);

}  // namespace theo
