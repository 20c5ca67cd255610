#include "engine/analysis/velocity_budget.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "engine/core/number_text.hpp"
#include "engine/core/config_error.hpp"

namespace theo::analysis {
namespace {

constexpr double kFractionTolerance = 1e-10;  ///< f1 resolution of minimum and band edges [-]

void require(bool ok, const std::string& what) {
  if (!ok) throw ConfigError("velocity budget: " + what);
}

/// Largest ΔV [m/s] a stage can give with unlimited propellant: V_e ln(1/ε) (infinite if ε = 0).
double stage_delta_v_limit_m_s(const BudgetStage& stage, double g0_m_s2) {
  return stage.specific_impulse_s * g0_m_s2 * -std::log(stage.inert_fraction);
}

double glow_or_infinity(const TwoStageBudget& budget, double f1) {
  return two_stage_glow_kg(budget, f1).value_or(std::numeric_limits<double>::infinity());
}

}  // namespace

double inert_mass_kg(double propellant_kg, double inert_fraction) {
  return inert_fraction * propellant_kg / (1.0 - inert_fraction);
}

std::optional<StageMasses> size_stage(double delta_v_m_s, double exhaust_velocity_m_s,
                                      double inert_fraction, double mass_above_kg) {
  const double mass_ratio = std::exp(delta_v_m_s / exhaust_velocity_m_s);  // R = m0 / m_burnout
  if (!std::isfinite(mass_ratio) || inert_fraction * mass_ratio >= 1.0) return std::nullopt;
  const double propellant_kg = mass_above_kg * (mass_ratio - 1.0) * (1.0 - inert_fraction) /
                               (1.0 - inert_fraction * mass_ratio);
  const double inert_kg = inert_mass_kg(propellant_kg, inert_fraction);
  return StageMasses{delta_v_m_s, propellant_kg, inert_kg, mass_above_kg,
                     mass_above_kg + propellant_kg + inert_kg};
}

std::optional<std::vector<StageMasses>> size_serial_stages(const std::vector<BudgetStage>& stages,
                                                           const std::vector<double>& delta_v_m_s,
                                                           double payload_kg, double g0_m_s2) {
  if (stages.size() != delta_v_m_s.size()) {
    throw std::invalid_argument("size_serial_stages: one ΔV per stage required");
  }
  std::vector<StageMasses> sized(stages.size());
  double mass_above_kg = payload_kg;
  for (std::size_t i = stages.size(); i-- > 0;) {
    const auto stage = size_stage(delta_v_m_s[i], stages[i].specific_impulse_s * g0_m_s2,
                                  stages[i].inert_fraction, mass_above_kg);
    if (!stage) return std::nullopt;
    sized[i] = *stage;
    mass_above_kg = stage->ignition_mass_kg;
  }
  return sized;
}

void validate(const TwoStageBudget& budget) {
  const auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  require(positive(budget.total_delta_v_m_s),
          "total ΔV " + number_text(budget.total_delta_v_m_s) + " m/s must be > 0");
  require(positive(budget.payload_kg),
          "payload " + number_text(budget.payload_kg) + " kg must be > 0");
  require(positive(budget.g0_m_s2), "g0 " + number_text(budget.g0_m_s2) + " m/s^2 must be > 0");
  for (std::size_t i = 0; i < budget.stages.size(); ++i) {
    const auto& stage = budget.stages[i];
    const std::string name = "stage " + std::to_string(i + 1);
    require(positive(stage.specific_impulse_s),
            name + " Isp " + number_text(stage.specific_impulse_s) + " s must be > 0");
    require(stage.inert_fraction >= 0.0 && stage.inert_fraction < 1.0,
            name + " inert fraction " + number_text(stage.inert_fraction) +
                " must be in [0, 1)");
  }
}

std::optional<std::vector<StageMasses>> size_two_stage(const TwoStageBudget& budget, double f1) {
  if (!(f1 >= 0.0 && f1 <= 1.0)) throw std::invalid_argument("size_two_stage: f1 outside [0, 1]");
  const std::vector<BudgetStage> stages(budget.stages.begin(), budget.stages.end());
  return size_serial_stages(
      stages, {f1 * budget.total_delta_v_m_s, (1.0 - f1) * budget.total_delta_v_m_s},
      budget.payload_kg, budget.g0_m_s2);
}

std::optional<double> two_stage_glow_kg(const TwoStageBudget& budget, double f1) {
  const auto sized = size_two_stage(budget, f1);
  if (!sized) return std::nullopt;
  return sized->front().ignition_mass_kg;
}

std::vector<CurvePoint> two_stage_curve(const TwoStageBudget& budget, int steps) {
  require(steps >= 2, "curve steps " + std::to_string(steps) + " must be >= 2");
  std::vector<CurvePoint> curve;
  curve.reserve(static_cast<std::size_t>(steps));
  for (int i = 0; i < steps; ++i) {
    const double f1 = static_cast<double>(i) / (steps - 1);
    curve.push_back({f1, two_stage_glow_kg(budget, f1)});
  }
  return curve;
}

FractionRange two_stage_feasible_f1(const TwoStageBudget& budget) {
  const double limit1 = stage_delta_v_limit_m_s(budget.stages[0], budget.g0_m_s2);
  const double limit2 = stage_delta_v_limit_m_s(budget.stages[1], budget.g0_m_s2);
  const FractionRange range{std::max(0.0, 1.0 - limit2 / budget.total_delta_v_m_s),
                            std::min(1.0, limit1 / budget.total_delta_v_m_s)};
  require(range.lo < range.hi,
          "total ΔV " + number_text(budget.total_delta_v_m_s) +
              " m/s is not below the two-stage limit V_e1 ln(1/ε1) + V_e2 ln(1/ε2) = " +
              number_text(limit1 + limit2) + " m/s (unlimited propellant): infeasible");
  return range;
}

Minimum two_stage_minimum(const TwoStageBudget& budget) {
  const FractionRange range = two_stage_feasible_f1(budget);
  return golden_section_minimum([&](double f1) { return glow_or_infinity(budget, f1); }, range.lo,
                                range.hi, kFractionTolerance);
}

FlatBand two_stage_flat_band(const TwoStageBudget& budget, const Minimum& minimum,
                             double tolerance) {
  require(std::isfinite(tolerance) && tolerance > 0.0,
          "flat-band tolerance " + number_text(tolerance) + " must be > 0");
  const FractionRange range = two_stage_feasible_f1(budget);
  const double threshold_kg = (1.0 + tolerance) * minimum.value;
  const auto excess = [&](double f1) { return glow_or_infinity(budget, f1) - threshold_kg; };
  const double lo = excess(range.lo) <= 0.0
                        ? range.lo
                        : bisect_root(excess, range.lo, minimum.argument, kFractionTolerance);
  const double hi = excess(range.hi) <= 0.0
                        ? range.hi
                        : bisect_root(excess, minimum.argument, range.hi, kFractionTolerance);
  return {tolerance, lo, hi};
}

}  // namespace theo::analysis
