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
///   global = "cmaes"                      # or "sade", "none" (engine/optimize/global_search.hpp): a global
///   islands = 2                           # search per island and integer combination first (the seed
///   global_evaluations = 3000             # sweep's best cases in its first population), each
///   penalty = 10.0                        # island's best point then polished by `algorithm`
///   seed = 1                              # the searches' random streams (--seed overrides)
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
#include "engine/optimize/global_search.hpp"
#include "engine/optimize/nlp_solver.hpp"
#include "io/study/study.hpp"
#include "io/study/sweep_spec.hpp"

namespace theo {

struct OptimizeSpec {
  FlightDesignSpec design;   ///< objective, targets, continuous variables (intervals), bounds
  /// The integer variables, each an IntegerChoices dimension: every combination (first key
  /// outermost) is a problem of its own.
  DesignSpace integers;
  NlpOptions solver;
  GlobalSearchOptions global;           ///< "none": the seeds go straight to the local solver
  std::size_t seeds = 4;                ///< seeds optimized per integer combination
  std::optional<SweepSpec> seed_sweep;  ///< sweep axes over continuous variables, within their bounds

  static constexpr ValueRange kSeeds = ranges::kCount;
  /// The first rule broken, the field named by its path from [optimize] ("target_fraction",
  /// "max_evaluations", "variables.<key>.max", "seed_sweep.<key>", "seeds"): the design spec's,
  /// the solver's, the global search's ("global", "islands", ...), the seed count, and every seed-sweep axis a continuous variable with its
  /// values inside the variable's bounds. None when every rule holds.
  std::optional<FieldViolation> violation() const;
};

/// Reads the study's `[optimize]` table; throws ConfigError (file, key path, value, expectation).
OptimizeSpec read_optimize_spec(const Study& study);

}  // namespace theo
