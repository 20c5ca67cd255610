#pragma once
/// Integrator settings (study `[integrator]`).
#include <optional>

#include "engine/core/field_violation.hpp"

namespace theo {

enum class IntegratorMethod {
  /// Dormand–Prince 5(4), error-controlled, with its 4th-order dense output for event location.
  DormandPrince45,
  /// Classical fixed-step RK4 (thesis §5.2 recommends dt = 0.1 s), kept for comparison.
  FixedRk4,
};

/// The local error allowed per adaptive step is, per component, atol + rtol |y|: the absolute
/// tolerances set the floor that tightening `relative_tolerance` alone cannot go below (with the
/// defaults, rtol |r| = 0.064 m already exceeds the 1 mm position floor at rtol 1e-8; below rtol
/// ~1e-10 the floors rule). bench/README.md shows burnout converging as both are tightened.
struct IntegratorOptions {
  IntegratorMethod method = IntegratorMethod::DormandPrince45;
  double relative_tolerance = 1e-8;  ///< local error per step relative to |y| [-] (bench/: meets the accuracy goal)
  /// If set, the relative tolerance from booster separation on [-] (a vehicle with boosters only).
  /// Why a second one: the burnout error is made in the booster phase, where steps cross the
  /// transonic drag table's knots (kinks the embedded error estimate sees only in part); after
  /// separation the flight is smooth and the estimate honest, so a looser tolerance there costs
  /// little accuracy (bench/README.md, "Engine speed side by side": 5x looser after separation left
  /// the Table 2.4 samples' worst burnout error unchanged, 10x did not). Unset: relative_tolerance
  /// throughout.
  std::optional<double> relative_tolerance_after_boosters;
  double position_tolerance_m = 1e-3;   ///< absolute local error allowance, position [m]
  double velocity_tolerance_m_s = 1e-6; ///< absolute local error allowance, velocity [m/s]
  double mass_tolerance_kg = 1e-3;      ///< absolute local error allowance, mass [kg]
  double fixed_step_s = 0.1;         ///< RK4 step [s]
  double max_step_s = 50.0;          ///< largest adaptive step [s]
  double initial_step_s = 0.5;       ///< first adaptive step trial [s]
  int max_steps = 1000000;           ///< safety stop against step-size collapse
  /// Adaptive only: a step cut short to land on a time event is first tried with RK4(3)
  /// (4 evaluations instead of Dormand–Prince's 6) when that pair's last error estimate says it
  /// meets the same tolerance over that length; the error test decides, and a failed try falls
  /// back to Dormand–Prince on the same step. Off: Dormand–Prince only.
  bool low_order_forced_steps = true;

  static constexpr ValueRange kRelativeTolerance{1e-14, 1e-2};
  static constexpr ValueRange kAbsoluteTolerance = ranges::kPositive;
  static constexpr ValueRange kFixedStep{0.0, 10.0, true, false};
  static constexpr ValueRange kStep = ranges::kPositive;
  static constexpr ValueRange kMaxSteps = ranges::kCount;
  /// The first field outside its range (the constants above; NaN is outside every range), or none.
  std::optional<FieldViolation> violation() const;
  /// Throws ConfigError "<field> = <value>: must be <constraint>" for the first violation.
  void validate() const;

  /// The converged reference the accuracy benchmarks compare against (bench/README.md, issue 10):
  /// Dormand–Prince on every step at relative tolerance kReferenceRelativeTolerance throughout (none
  /// looser after booster separation), steps of at most kReferenceMaxStep_s; the absolute tolerances
  /// and step limits as in these options.
  IntegratorOptions converged_reference() const;
  static constexpr double kReferenceRelativeTolerance = 1e-12;
  static constexpr double kReferenceMaxStep_s = 0.25;
};

}  // namespace theo
