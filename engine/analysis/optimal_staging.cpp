#include "engine/analysis/optimal_staging.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/analysis/bracketed_search.hpp"
#include "engine/core/number_text.hpp"
#include "engine/core/config_error.hpp"

namespace theo::analysis {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw ConfigError("optimal staging: " + what);
}

/// ΔV_s(u) = V_e ln((1 - u/V_e) / ε) [m/s], u = -1/λ [m/s].
double stage_delta_v_m_s(const SerialStage& stage, double u_m_s) {
  return stage.exhaust_velocity_m_s *
         std::log((1.0 - u_m_s / stage.exhaust_velocity_m_s) / stage.inert_fraction);
}

double total_delta_v_m_s(const std::vector<SerialStage>& stages, double u_m_s) {
  double sum = 0.0;
  for (const auto& stage : stages) sum += stage_delta_v_m_s(stage, u_m_s);
  return sum;
}

void validate(const OptimalStagingInputs& inputs) {
  require(!inputs.stages.empty(), "at least one stage is required");
  for (std::size_t i = 0; i < inputs.stages.size(); ++i) {
    const auto& stage = inputs.stages[i];
    const std::string name = "stage " + std::to_string(i + 1);
    require(std::isfinite(stage.exhaust_velocity_m_s) && stage.exhaust_velocity_m_s > 0.0,
            name + " exhaust velocity " + number_text(stage.exhaust_velocity_m_s) +
                " m/s must be > 0");
    require(stage.inert_fraction > 0.0 && stage.inert_fraction < 1.0,
            name + " inert fraction " + number_text(stage.inert_fraction) +
                " must be in (0, 1)");
  }
  require(std::isfinite(inputs.burnout_velocity_m_s) && inputs.burnout_velocity_m_s > 0.0,
          "burnout velocity " + number_text(inputs.burnout_velocity_m_s) + " m/s must be > 0");
  require(std::isfinite(inputs.payload_kg) && inputs.payload_kg > 0.0,
          "payload " + number_text(inputs.payload_kg) + " kg must be > 0");
}

}  // namespace

double staging_velocity_limit_m_s(const std::vector<SerialStage>& stages) {
  return total_delta_v_m_s(stages, 0.0);
}

OptimalStaging optimal_staging(const OptimalStagingInputs& inputs) {
  validate(inputs);
  const auto& stages = inputs.stages;
  const double v_b = inputs.burnout_velocity_m_s;
  const double limit_m_s = staging_velocity_limit_m_s(stages);
  require(v_b < limit_m_s, "burnout velocity " + number_text(v_b) +
                               " m/s is not below the limit of infinitely heavy stages, "
                               "Σ -V_e ln ε = " + number_text(limit_m_s) + " m/s: no solution");

  // u_max = min_s V_e,s (1 - ε_s); the stage attaining it gets π = 1 (no propellant) there.
  const auto u_limit = [](const SerialStage& s) { return s.exhaust_velocity_m_s * (1.0 - s.inert_fraction); };
  const auto binding = std::min_element(stages.begin(), stages.end(),
      [&](const SerialStage& a, const SerialStage& b) { return u_limit(a) < u_limit(b); });
  const double u_max_m_s = u_limit(*binding);
  const double floor_m_s = total_delta_v_m_s(stages, u_max_m_s);
  require(v_b > floor_m_s,
          "burnout velocity " + number_text(v_b) + " m/s is not above " +
              number_text(floor_m_s) + " m/s, below which the optimum gives stage " +
              std::to_string(binding - stages.begin() + 1) + " no propellant: remove that stage");

  const double u_m_s = bisect_root([&](double u) { return total_delta_v_m_s(stages, u) - v_b; },
                                   0.0, u_max_m_s, 0.0);

  OptimalStaging result;
  result.lagrange_multiplier_s_m = -1.0 / u_m_s;
  result.stages.resize(stages.size());
  double mass_above_kg = inputs.payload_kg;
  for (std::size_t i = stages.size(); i-- > 0;) {
    const double v_e = stages[i].exhaust_velocity_m_s;
    const double eps = stages[i].inert_fraction;
    const double ratio = eps * u_m_s / ((1.0 - eps) * (v_e - u_m_s));  // Eq. 6.8 with λ = -1/u
    const double initial_kg = mass_above_kg / ratio;
    const double stage_kg = initial_kg - mass_above_kg;
    result.stages[i] = {ratio, stage_delta_v_m_s(stages[i], u_m_s), initial_kg,
                        (1.0 - eps) * stage_kg, eps * stage_kg};
    mass_above_kg = initial_kg;
  }
  result.glow_kg = mass_above_kg;
  result.overall_payload_ratio = inputs.payload_kg / mass_above_kg;
  return result;
}

}  // namespace theo::analysis
