#include "engine/analysis/half_stage_budget.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "engine/core/number_text.hpp"
#include "engine/core/config_error.hpp"

namespace theo::analysis {
namespace {

constexpr double kFractionTolerance = 1e-9;  ///< f resolution of the refined minimum [-]
/// Rounding slack on f_A + f_B <= 1 [-]: grid fractions i/n + j/n may exceed 1 by an ulp.
constexpr double kFractionSumSlack = 1e-12;

void require(bool ok, const std::string& what) {
  if (!ok) throw ConfigError("2.5-stage velocity budget: " + what);
}

bool positive(double x) { return std::isfinite(x) && x > 0.0; }

double glow_or_infinity(const HalfStageBudget& budget, double f_a, double f_b) {
  if (f_a < 0.0 || f_b < 0.0 || f_a + f_b > 1.0) return std::numeric_limits<double>::infinity();
  const auto sized = size_half_stage(budget, f_a, f_b);
  return sized ? sized->glow_kg : std::numeric_limits<double>::infinity();
}

}  // namespace

void validate(const HalfStageBudget& budget) {
  require(positive(budget.total_delta_v_m_s),
          "total ΔV " + number_text(budget.total_delta_v_m_s) + " m/s must be > 0");
  require(positive(budget.payload_kg),
          "payload " + number_text(budget.payload_kg) + " kg must be > 0");
  require(positive(budget.g0_m_s2), "g0 " + number_text(budget.g0_m_s2) + " m/s^2 must be > 0");
  const BoosterSet& b = budget.boosters;
  require(b.count >= 0, "booster count " + std::to_string(b.count) + " must be >= 0");
  if (b.count > 0) {
    require(positive(b.propellant_kg_each),
            "booster propellant " + number_text(b.propellant_kg_each) + " kg must be > 0");
    require(std::isfinite(b.inert_kg_each) && b.inert_kg_each >= 0.0,
            "booster inert mass " + number_text(b.inert_kg_each) + " kg must be >= 0");
    require(positive(b.specific_impulse_s),
            "booster Isp " + number_text(b.specific_impulse_s) + " s must be > 0");
    require(positive(b.mass_flow_kg_s_each),
            "booster mass flow " + number_text(b.mass_flow_kg_s_each) + " kg/s must be > 0");
  }
  require(positive(budget.core.specific_impulse_s),
          "core Isp " + number_text(budget.core.specific_impulse_s) + " s must be > 0");
  require(positive(budget.core.mass_flow_kg_s),
          "core mass flow " + number_text(budget.core.mass_flow_kg_s) + " kg/s must be > 0");
  require(budget.core.inert_fraction >= 0.0 && budget.core.inert_fraction < 1.0,
          "core inert fraction " + number_text(budget.core.inert_fraction) +
              " must be in [0, 1)");
  require(positive(budget.upper.specific_impulse_s),
          "upper-stage Isp " + number_text(budget.upper.specific_impulse_s) + " s must be > 0");
  require(budget.upper.inert_fraction >= 0.0 && budget.upper.inert_fraction < 1.0,
          "upper-stage inert fraction " + number_text(budget.upper.inert_fraction) +
              " must be in [0, 1)");
}

double phase_a_exhaust_velocity_m_s(const HalfStageBudget& budget) {
  const BoosterSet& b = budget.boosters;
  const double booster_flow_kg_s = b.count * b.mass_flow_kg_s_each;
  const double core_flow_kg_s = budget.core.mass_flow_kg_s;
  return budget.g0_m_s2 *
         (booster_flow_kg_s * b.specific_impulse_s +
          core_flow_kg_s * budget.core.specific_impulse_s) /
         (booster_flow_kg_s + core_flow_kg_s);
}

std::optional<HalfStageSizing> size_half_stage(const HalfStageBudget& budget, double f_a,
                                               double f_b) {
  if (!(f_a >= 0.0 && f_b >= 0.0 && f_a + f_b <= 1.0 + kFractionSumSlack)) {
    throw std::invalid_argument("size_half_stage: need f_a, f_b >= 0 and f_a + f_b <= 1");
  }
  const double dv_a = f_a * budget.total_delta_v_m_s;
  const double dv_b = f_b * budget.total_delta_v_m_s;
  const double dv_c = std::max(0.0, 1.0 - f_a - f_b) * budget.total_delta_v_m_s;

  const auto upper = size_stage(dv_c, budget.upper.specific_impulse_s * budget.g0_m_s2,
                                budget.upper.inert_fraction, budget.payload_kg);
  if (!upper) return std::nullopt;

  // Unknowns x = core propellant in phase A, y = core propellant in phase B. With
  // M = upper-stage ignition mass, k = ε_c/(1-ε_c) (core inert = k (x + y)), a = R_A - 1,
  // b = R_B - 1, P / I = booster propellant / inert, the rocket equations of the phases,
  //   B: m_B0 = M + k(x+y) + y = R_B (M + k(x+y))
  //   A: m_A0 = m_B0 + I + P + x = R_A (m_B0 + I),
  // are linear:  (1 - a k) x - a (1 + k) y = a (M + I) - P  and  -b k x + (1 - b k) y = b M,
  // with determinant D = 1 - k (R_A R_B - 1): D > 0 is the core's ε_c R_A R_B < 1.
  const double mass_ratio_a = std::exp(dv_a / phase_a_exhaust_velocity_m_s(budget));
  const double mass_ratio_b = std::exp(dv_b / (budget.core.specific_impulse_s * budget.g0_m_s2));
  const double eps_c = budget.core.inert_fraction;
  if (!std::isfinite(mass_ratio_a * mass_ratio_b) || eps_c * mass_ratio_a * mass_ratio_b >= 1.0) {
    return std::nullopt;
  }
  const double k = eps_c / (1.0 - eps_c);
  const double a = mass_ratio_a - 1.0;
  const double b = mass_ratio_b - 1.0;
  const double m_upper_kg = upper->ignition_mass_kg;
  const double booster_propellant_kg = budget.boosters.count * budget.boosters.propellant_kg_each;
  const double booster_inert_kg = budget.boosters.count * budget.boosters.inert_kg_each;
  const double determinant = 1.0 - k * (mass_ratio_a * mass_ratio_b - 1.0);
  const double rhs_a = a * (m_upper_kg + booster_inert_kg) - booster_propellant_kg;
  const double rhs_b = b * m_upper_kg;
  const double core_a_kg = (rhs_a * (1.0 - b * k) + a * (1.0 + k) * rhs_b) / determinant;
  const double core_b_kg = ((1.0 - a * k) * rhs_b + b * k * rhs_a) / determinant;
  if (core_a_kg < 0.0 || core_b_kg < 0.0) return std::nullopt;  // boosters overshoot ΔV_A

  const double core_inert_kg = inert_mass_kg(core_a_kg + core_b_kg, eps_c);
  const double glow_kg = m_upper_kg + core_inert_kg + core_a_kg + core_b_kg +
                         booster_propellant_kg + booster_inert_kg;
  const double phase_a_propellant_kg = booster_propellant_kg + core_a_kg;
  const double phase_a_inert_ratio =
      phase_a_propellant_kg > 0.0 ? (booster_inert_kg + core_inert_kg) / phase_a_propellant_kg
                                  : std::numeric_limits<double>::infinity();
  return HalfStageSizing{dv_a,
                         dv_b,
                         dv_c,
                         booster_propellant_kg,
                         booster_inert_kg,
                         core_a_kg,
                         core_b_kg,
                         core_inert_kg,
                         upper->propellant_kg,
                         upper->inert_kg,
                         phase_a_inert_ratio,
                         glow_kg};
}

std::vector<SurfacePoint> half_stage_surface(const HalfStageBudget& budget, int steps) {
  require(steps >= 2, "surface steps " + std::to_string(steps) + " must be >= 2");
  std::vector<SurfacePoint> surface;
  const int last = steps - 1;
  for (int i = 0; i <= last; ++i) {
    for (int j = 0; i + j <= last; ++j) {
      const double f_a = static_cast<double>(i) / last;
      const double f_b = static_cast<double>(j) / last;
      const auto sized = size_half_stage(budget, f_a, f_b);
      surface.push_back({f_a, f_b, sized ? std::optional<double>(sized->glow_kg) : std::nullopt});
    }
  }
  return surface;
}

SurfaceMinimum half_stage_minimum(const HalfStageBudget& budget, int steps) {
  const auto surface = half_stage_surface(budget, steps);
  const SurfacePoint* best = nullptr;
  for (const auto& point : surface) {
    if (point.glow_kg && (!best || *point.glow_kg < *best->glow_kg)) best = &point;
  }
  require(best != nullptr, "no feasible (f_A, f_B) on a " + std::to_string(steps) +
                               "-step grid: ΔV_total " + number_text(budget.total_delta_v_m_s) +
                               " m/s is out of reach (or refine the grid)");
  SurfaceMinimum minimum{best->f_a, best->f_b, *best->glow_kg};
  // Zoom: sample a (2n+1)^2 grid of the window [f - w, f + w]^2 around the best point so far,
  // move to its best point, shrink the window to two sample steps, repeat. Unlike a nested 1-D
  // search this also converges to minima on the feasibility boundary (e.g. where the boosters
  // alone supply phase A and the core's phase-A share reaches zero).
  constexpr int kHalfSamples = 10;
  constexpr double kWindowShrink = 0.5;  // slow enough to follow a thin feasible sliver
  double half_width = 2.0 / (steps - 1);
  while (half_width / kHalfSamples > kFractionTolerance) {
    const double step = half_width / kHalfSamples;
    const SurfaceMinimum centre = minimum;
    for (int i = -kHalfSamples; i <= kHalfSamples; ++i) {
      for (int j = -kHalfSamples; j <= kHalfSamples; ++j) {
        const double f_a = centre.f_a + i * step;
        const double f_b = centre.f_b + j * step;
        const double glow_kg = glow_or_infinity(budget, f_a, f_b);
        if (glow_kg < minimum.glow_kg) minimum = {f_a, f_b, glow_kg};
      }
    }
    half_width *= kWindowShrink;
  }
  return minimum;
}

VehiclePosition locate_half_stage_vehicle(const HalfStageBudget& budget,
                                          const HalfStageVehicle& vehicle) {
  const BoosterSet& b = budget.boosters;
  require(b.count > 0, "locating a vehicle needs boosters (count " + std::to_string(b.count) + ")");
  require(positive(vehicle.core_propellant_kg),
          "vehicle core propellant " + number_text(vehicle.core_propellant_kg) +
              " kg must be > 0");
  require(positive(vehicle.upper_propellant_kg),
          "vehicle upper-stage propellant " + number_text(vehicle.upper_propellant_kg) +
              " kg must be > 0");
  const double booster_burn_time_s = b.propellant_kg_each / b.mass_flow_kg_s_each;
  const double core_a_kg = budget.core.mass_flow_kg_s * booster_burn_time_s;
  require(core_a_kg <= vehicle.core_propellant_kg,
          "the core burns " + number_text(core_a_kg) + " kg during the " +
              number_text(booster_burn_time_s) + " s booster burn, more than its " +
              number_text(vehicle.core_propellant_kg) + " kg of propellant");
  const double upper_kg = budget.payload_kg + vehicle.upper_propellant_kg +
                          inert_mass_kg(vehicle.upper_propellant_kg, budget.upper.inert_fraction);
  const double core_inert_kg = inert_mass_kg(vehicle.core_propellant_kg, budget.core.inert_fraction);
  const double phase_b_start_kg = upper_kg + core_inert_kg + vehicle.core_propellant_kg - core_a_kg;
  const double booster_inert_kg = b.count * b.inert_kg_each;
  const double phase_a_end_kg = phase_b_start_kg + booster_inert_kg;
  const double glow_kg = phase_a_end_kg + b.count * b.propellant_kg_each + core_a_kg;

  const double dv_a = phase_a_exhaust_velocity_m_s(budget) * std::log(glow_kg / phase_a_end_kg);
  const double dv_b = budget.core.specific_impulse_s * budget.g0_m_s2 *
                      std::log(phase_b_start_kg / (phase_b_start_kg - (vehicle.core_propellant_kg - core_a_kg)));
  const double dv_c = budget.upper.specific_impulse_s * budget.g0_m_s2 *
                      std::log(upper_kg / (upper_kg - vehicle.upper_propellant_kg));
  const double dv = dv_a + dv_b + dv_c;
  const double f_a = dv_a / dv;
  const double f_b = dv_b / dv;
  const auto on_surface = size_half_stage(budget, f_a, f_b);
  return {f_a, f_b, dv, glow_kg,
          on_surface ? std::optional<double>(on_surface->glow_kg) : std::nullopt};
}

}  // namespace theo::analysis
