#include "engine/models/atmosphere_table.hpp"

#include <string>

#include "engine/core/config_error.hpp"
#include "engine/models/us76_constants.hpp"

namespace theo {
namespace {

/// Throws ConfigError unless every value is > 0 (or >= 0 when `zero_allowed`).
void require_positive(const std::vector<double>& values, bool zero_allowed, const std::string& what,
                      const char* quantity) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    if (v > 0.0 || (zero_allowed && v == 0.0)) continue;
    throw ConfigError(what + ": row " + std::to_string(i + 1) + ": " + quantity + " " +
                      std::to_string(v) + (zero_allowed ? " is negative: expected >= 0"
                                                        : " is not positive: expected > 0"));
  }
}

}  // namespace

TableAtmosphere::TableAtmosphere(const std::vector<double>& altitude_m,
                                 const std::vector<double>& density_kg_m3,
                                 const std::vector<double>& pressure_pa,
                                 const std::vector<double>& temperature_k, const std::string& what)
    : density_(altitude_m, density_kg_m3, what + " (density_kg_m3 vs altitude_m)"),
      pressure_(altitude_m, pressure_pa, what + " (pressure_pa vs altitude_m)"),
      temperature_(altitude_m, temperature_k, what + " (temperature_k vs altitude_m)") {
  require_positive(density_kg_m3, true, what, "density_kg_m3");
  require_positive(pressure_pa, true, what, "pressure_pa");
  require_positive(temperature_k, false, what, "temperature_k");
}

AtmosphereState TableAtmosphere::at(double altitude_m, std::size_t& hint) const {
  // The three tables share one grid, so the cursor found by the first serves the other two.
  const double temperature_k = temperature_.at(altitude_m, hint);
  return {temperature_k, pressure_.at(altitude_m, hint), density_.at(altitude_m, hint),
          us76::speed_of_sound_m_s(temperature_k)};
}

double TableAtmosphere::sound_speed_gradient_1_s(double altitude_m, std::size_t& hint) const {
  const double temperature_k = temperature_.at(altitude_m, hint);
  return us76::speed_of_sound_m_s(temperature_k) / (2.0 * temperature_k) * temperature_.slope(altitude_m, hint);
}

}  // namespace theo
