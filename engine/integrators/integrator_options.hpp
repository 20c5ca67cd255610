#pragma once
/// Integrator settings (study `[integrator]`).
namespace theo {

enum class IntegratorMethod {
  /// Dormand–Prince 5(4), error-controlled, with its 4th-order dense output for event location.
  DormandPrince45,
  /// Classical fixed-step RK4 (thesis §5.2 recommends dt = 0.1 s), kept for comparison.
  FixedRk4,
};

struct IntegratorOptions {
  IntegratorMethod method = IntegratorMethod::DormandPrince45;
  double relative_tolerance = 1e-8;  ///< local error per step relative to |y| [-] (bench/: meets the accuracy goal)
  double position_tolerance_m = 1e-3;   ///< absolute local error allowance, position [m]
  double velocity_tolerance_m_s = 1e-6; ///< absolute local error allowance, velocity [m/s]
  double mass_tolerance_kg = 1e-3;      ///< absolute local error allowance, mass [kg]
  double fixed_step_s = 0.1;         ///< RK4 step [s]
  double max_step_s = 50.0;          ///< largest adaptive step [s]
  double initial_step_s = 0.5;       ///< first adaptive step trial [s]
  int max_steps = 1000000;           ///< safety stop against step-size collapse
};

}  // namespace theo
