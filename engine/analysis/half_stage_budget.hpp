#pragma once
/// Velocity budget of a 2.5-stage vehicle (thesis §6.2.2, Eq. 6.13-6.14, Figs. 7.9 / 7.26-7.41):
/// boosters strap on to a core, an upper stage sits on the core. The ascent is split in three
/// phases with ΔV fractions f_A + f_B + f_C = 1:
///   A  boosters and core burn together, exhaust velocity mass-flow averaged (Eq. 6.13);
///   B  the core alone after booster separation;
///   C  the upper stage.
/// As in the thesis, the booster propellant is given and the core burns whatever phase A needs
/// beyond it (Eq. 6.14: m_core,A = m_booster+core - m_boost); the mass flows only weight the
/// exhaust velocity. Unlike the thesis's "three serial stages" shortcut, the masses here solve the
/// rocket equation of each phase exactly: the core's inert mass, ε_core/(1-ε_core) times all core
/// propellant (phases A and B), rides through phase B and is dropped only at core burnout; only
/// the booster inert mass is dropped after phase A. With no boosters this is exactly a two-stage
/// vehicle with f1 = f_A + f_B. The thesis's re-evaluated phase-A inert ratio is reported as an
/// output (phase_a_inert_ratio).
#include <optional>
#include <vector>

#include "engine/analysis/velocity_budget.hpp"
#include "engine/core/units.hpp"

namespace theo::analysis {

/// Identical strap-on boosters, all separated together at burnout.
struct BoosterSet {
  int count;                    ///< number of boosters [-], >= 0 (0: no boosters)
  double propellant_kg_each;    ///< propellant per booster [kg], fixed (the thesis's m_boost / count)
  double inert_kg_each;         ///< inert (dry) mass per booster [kg]
  double specific_impulse_s;    ///< booster Isp [s]
  double mass_flow_kg_s_each;   ///< propellant mass flow per booster [kg/s]
};

/// The core stage that burns in phases A and B.
struct CoreStage {
  double specific_impulse_s;  ///< core Isp [s]
  double inert_fraction;      ///< core ε = m_i / (m_i + m_p) [-], in [0, 1)
  double mass_flow_kg_s;      ///< core propellant mass flow, all core engines [kg/s]
};

struct HalfStageBudget {
  double total_delta_v_m_s;  ///< ΔV_total the propellant must supply [m/s]
  double payload_kg;         ///< burnout payload above the upper stage [kg]
  BoosterSet boosters;
  CoreStage core;
  BudgetStage upper;         ///< upper stage (phase C)
  double g0_m_s2 = units::kStandardGravity_m_s2;  ///< g0 converting Isp to V_e [m/s^2]
};

/// Throws theo::ConfigError naming the offending quantity unless all masses, Isps, flows and g0
/// are finite and > 0 (booster count, propellant, inert mass and flow may be 0 only together
/// with count 0), and inert fractions are in [0, 1).
void validate(const HalfStageBudget& budget);

/// Phase-A exhaust velocity [m/s], Eq. 6.13:
/// (n ṁ_b V_e,b + ṁ_c V_e,c) / (n ṁ_b + ṁ_c), V_e = Isp g0.
double phase_a_exhaust_velocity_m_s(const HalfStageBudget& budget);

/// A 2.5-stage vehicle sized for (f_A, f_B).
struct HalfStageSizing {
  double delta_v_a_m_s;               ///< phase A ΔV [m/s]
  double delta_v_b_m_s;               ///< phase B ΔV [m/s]
  double delta_v_c_m_s;               ///< phase C ΔV [m/s]
  double booster_propellant_kg;       ///< all boosters [kg]
  double booster_inert_kg;            ///< all boosters [kg]
  double core_propellant_phase_a_kg;  ///< core propellant burned with the boosters [kg] (Eq. 6.14)
  double core_propellant_phase_b_kg;  ///< core propellant burned after separation [kg]
  double core_inert_kg;               ///< ε_c/(1-ε_c) x all core propellant [kg]
  double upper_propellant_kg;         ///< [kg]
  double upper_inert_kg;              ///< [kg]
  /// The thesis's re-evaluated phase-A inert ratio: (booster inert + core inert) / phase-A
  /// propellant (booster + core phase A) [-]. Reported, not used (the sizing is exact).
  double phase_a_inert_ratio;
  double glow_kg;                     ///< lift-off mass [kg]
};

/// Sizes the vehicle for f_A, f_B (f_C = 1 - f_A - f_B); empty when infeasible: no finite core
/// reaches ΔV_A + ΔV_B (ε_c exp(ΔV_A/V_e,A + ΔV_B/V_e,c) >= 1), the upper stage is infeasible, or
/// the booster propellant alone gives more than ΔV_A (the core would need negative propellant).
/// Throws std::invalid_argument unless f_A, f_B >= 0 and f_A + f_B <= 1 (1e-12 rounding slack).
std::optional<HalfStageSizing> size_half_stage(const HalfStageBudget& budget, double f_a,
                                               double f_b);

/// One point of the GLOW(f_A, f_B) surface.
struct SurfacePoint {
  double f_a;                     ///< [-]
  double f_b;                     ///< [-]
  std::optional<double> glow_kg;  ///< [kg]; empty when infeasible
};

/// GLOW on the triangle f_A = i h, f_B = j h, i + j <= steps - 1, h = 1 / (steps - 1), rows of
/// constant f_A. Throws theo::ConfigError if steps < 2.
std::vector<SurfacePoint> half_stage_surface(const HalfStageBudget& budget, int steps);

struct SurfaceMinimum {
  double f_a;      ///< [-]
  double f_b;      ///< [-]
  double glow_kg;  ///< [kg]
};

/// Minimum of the surface: best feasible point of the `steps` grid, refined by zooming grids
/// (21 x 21 samples, window halving per round, starting at +-2 grid steps) to 1e-9 in f.
/// Finds minima on the feasibility boundary too; assumes the grid's best point lies in the basin
/// of the global minimum. Throws theo::ConfigError when no grid point is feasible.
SurfaceMinimum half_stage_minimum(const HalfStageBudget& budget, int steps);

/// An actual vehicle: the boosters of the budget plus these propellant loads.
struct HalfStageVehicle {
  double core_propellant_kg;   ///< all core propellant [kg]
  double upper_propellant_kg;  ///< [kg]
};

/// Where a vehicle sits on the surface (the thesis's yellow dot). The core propellant burned in
/// phase A is core flow x booster burn time (booster propellant / booster flow); each phase's ΔV
/// is the rocket equation over its actual masses, inert masses from the budget's inert fractions.
struct VehiclePosition {
  double f_a;                ///< ΔV_A / ΔV_vehicle [-]
  double f_b;                ///< ΔV_B / ΔV_vehicle [-]
  double delta_v_m_s;        ///< the vehicle's ideal ΔV, ΔV_A + ΔV_B + ΔV_C [m/s]
  double glow_kg;            ///< the vehicle's lift-off mass [kg]
  /// GLOW of the budget surface (budget's ΔV_total) at (f_a, f_b) [kg]; empty when infeasible.
  std::optional<double> surface_glow_kg;
};

/// Throws theo::ConfigError when a propellant load is not > 0, when the core runs dry before the
/// boosters burn out, or when there are no boosters.
VehiclePosition locate_half_stage_vehicle(const HalfStageBudget& budget,
                                          const HalfStageVehicle& vehicle);

}  // namespace theo::analysis
