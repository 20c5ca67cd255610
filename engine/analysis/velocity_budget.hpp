#pragma once
/// Velocity-budget sizing (thesis §6.2.2): propellant for a stage from its ΔV share by Eq. 6.11,
/// inert mass from the inert fraction (Eq. 7.1), stages sized from the top down, and for a
/// two-stage vehicle the GLOW(f1) curve of Fig. 6.5 with its exact minimum and flat band.
#include <array>
#include <optional>
#include <vector>

#include "engine/analysis/bracketed_search.hpp"
#include "engine/core/units.hpp"

namespace theo::analysis {

/// One stage as the budget sees it: engine efficiency and structural efficiency only.
struct BudgetStage {
  double specific_impulse_s;  ///< Isp [s]; exhaust velocity V_e = Isp * g0
  double inert_fraction;      ///< ε = m_i / (m_i + m_p) [-] (Eq. 6.1 / 7.1), in [0, 1)
};

/// Masses of one sized stage.
struct StageMasses {
  double delta_v_m_s;       ///< ΔV this stage delivers [m/s]
  double propellant_kg;     ///< m_p [kg] (Eq. 6.11)
  double inert_kg;          ///< m_i = ε m_p / (1 - ε) [kg] (Eq. 7.1 solved for m_i)
  double mass_above_kg;     ///< everything this stage carries: payload and upper stages, m_b [kg]
  double ignition_mass_kg;  ///< mass_above + propellant + inert [kg]
};

/// Inert mass [kg] of a stage holding `propellant_kg` with inert fraction ε: Eq. 7.1,
/// ε = m_i / (m_i + m_p), solved for m_i gives ε m_p / (1 - ε). The thesis prints this as
/// Eq. 7.2 "m_i = ε m_p / (1 - m_p)", a misprint (the denominator mixes a mass into 1 - ε); its own
/// Table 7.3 (1,500,000 kg at 0.06 -> 95,745 kg) follows ε m_p / (1 - ε).
double inert_mass_kg(double propellant_kg, double inert_fraction);

/// Sizes one stage by Eq. 6.11: with R = exp(ΔV / V_e),
/// m_p = m_b (R - 1)(1 - ε) / (1 - ε R). Empty when ε R >= 1: no finite stage with this inert
/// fraction reaches the ΔV. Arguments: ΔV >= 0 [m/s], V_e > 0 [m/s], ε in [0, 1), m_b > 0 [kg].
std::optional<StageMasses> size_stage(double delta_v_m_s, double exhaust_velocity_m_s,
                                      double inert_fraction, double mass_above_kg);

/// Sizes serial stages (bottom first) from the top down: the top stage carries `payload_kg`, each
/// stage below carries the ignition mass of the one above. `delta_v_m_s[i]` is stage i's share.
/// Empty when any stage is infeasible. Throws std::invalid_argument on mismatched sizes.
std::optional<std::vector<StageMasses>> size_serial_stages(const std::vector<BudgetStage>& stages,
                                                           const std::vector<double>& delta_v_m_s,
                                                           double payload_kg, double g0_m_s2);

/// Inputs of the two-stage budget of Table 6.1 / Fig. 6.5.
struct TwoStageBudget {
  double total_delta_v_m_s;              ///< ΔV_total the propellant must supply [m/s]
  double payload_kg;                     ///< burnout payload m_b above stage 2 [kg]
  std::array<BudgetStage, 2> stages;     ///< stage 1 (bottom), stage 2 (top)
  double g0_m_s2 = units::kStandardGravity_m_s2;  ///< g0 converting Isp to V_e [m/s^2]
};

/// Throws theo::ConfigError naming the offending quantity unless ΔV > 0, payload > 0, Isp > 0,
/// ε in [0, 1) and g0 > 0, all finite.
void validate(const TwoStageBudget& budget);

/// Both stages sized for stage-1 fraction f1 (ΔV_1 = f1 ΔV, ΔV_2 = (1 - f1) ΔV, Eq. 6.12);
/// bottom stage first. Empty when infeasible. Throws std::invalid_argument if f1 is outside [0, 1].
std::optional<std::vector<StageMasses>> size_two_stage(const TwoStageBudget& budget, double f1);

/// GLOW [kg] at stage-1 fraction f1, or empty when infeasible.
std::optional<double> two_stage_glow_kg(const TwoStageBudget& budget, double f1);

/// One point of the GLOW(f1) curve.
struct CurvePoint {
  double f1;                      ///< stage-1 ΔV fraction [-]
  std::optional<double> glow_kg;  ///< GLOW [kg]; empty when infeasible
};

/// GLOW at f1 = i / (steps - 1), i = 0 .. steps - 1. Throws theo::ConfigError if steps < 2.
std::vector<CurvePoint> two_stage_curve(const TwoStageBudget& budget, int steps);

/// The closed range of f1 in which both stages are feasible: stage s can give at most
/// V_e,s ln(1/ε_s), so f1 < V_e1 ln(1/ε1) / ΔV and 1 - f1 < V_e2 ln(1/ε2) / ΔV, clipped to [0, 1].
/// The ends themselves may be infeasible (GLOW -> infinity there). Throws theo::ConfigError when
/// the range is empty, i.e. ΔV >= V_e1 ln(1/ε1) + V_e2 ln(1/ε2).
struct FractionRange {
  double lo;  ///< [-]
  double hi;  ///< [-]
};
FractionRange two_stage_feasible_f1(const TwoStageBudget& budget);

/// Exact minimum of GLOW(f1) [f1 -, GLOW kg] by golden section on the feasible range, to 1e-10 in
/// f1. ln GLOW is a sum of convex functions of f1 (each stage adds ΔV/V_e + ln(1-ε) -
/// ln(1 - ε exp(ΔV/V_e))), so GLOW is unimodal and the search is exact up to its tolerance.
Minimum two_stage_minimum(const TwoStageBudget& budget);

/// The thesis's "stability" (§6.2.2): how far f1 can move from the optimum before GLOW grows by
/// more than `tolerance` (relative). Defined as the f1 interval [lo, hi] where
/// GLOW(f1) <= (1 + tolerance) GLOW_min; it is one interval because ln GLOW is convex.
/// A wide band is a stable (forgiving) design region; width() is the measure reported.
struct FlatBand {
  double tolerance;  ///< relative GLOW excess allowed [-]
  double lo;         ///< lower f1 edge [-]
  double hi;         ///< upper f1 edge [-]
  double width() const { return hi - lo; }
};

/// Flat band around `minimum` (from two_stage_minimum), edges by bisection to 1e-10 in f1.
/// Throws theo::ConfigError unless tolerance > 0 and finite.
FlatBand two_stage_flat_band(const TwoStageBudget& budget, const Minimum& minimum,
                             double tolerance);

}  // namespace theo::analysis
