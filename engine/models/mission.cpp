#include "engine/models/mission.hpp"

#include <cmath>

#include "engine/models/geodetic.hpp"

namespace theo {

namespace {

constexpr double kDeg = units::kRadPerDeg;

bool positive(double v) { return v > 0 && v < 1e300; }  // also rejects NaN and inf
bool fraction_open(double v) { return v > 0 && v < 1; }
bool angle_up_to_90_deg(double v_rad) { return v_rad > 0 && v_rad <= 90.0 * kDeg; }

}  // namespace

std::optional<FieldViolation> LaunchSite::violation() const {
  if (auto v = position_violation("geocentric_latitude_rad", geocentric_latitude_rad, "longitude_rad", longitude_rad)) {
    return v;
  }
  return range_violation("azimuth_rad", azimuth_rad, kAzimuth);
}

void LaunchSite::validate() const { throw_if_violated(violation()); }

std::optional<FieldViolation> SuccessTolerances::violation() const {
  if (!fraction_open(altitude_fraction)) return FieldViolation{"altitude_fraction", altitude_fraction, "in (0, 1)"};
  if (!fraction_open(velocity_fraction)) return FieldViolation{"velocity_fraction", velocity_fraction, "in (0, 1)"};
  if (!angle_up_to_90_deg(flight_path_angle_rad)) {
    return FieldViolation{"flight_path_angle_rad", flight_path_angle_rad, "in (0, 90] deg"};
  }
  if (!std::isfinite(partial_fpa_min_rad)) return FieldViolation{"partial_fpa_min_rad", partial_fpa_min_rad, "finite"};
  if (!(std::isfinite(partial_fpa_max_rad) && partial_fpa_max_rad > partial_fpa_min_rad)) {
    return FieldViolation{"partial_fpa_max_rad", partial_fpa_max_rad,
                          "finite and greater than the partial band's minimum (partial_fpa_min)"};
  }
  return std::nullopt;
}

void SuccessTolerances::validate() const { throw_if_violated(violation()); }

std::optional<FieldViolation> StructuralLimits::violation() const {
  if (!positive(max_dynamic_pressure_pa)) return FieldViolation{"max_dynamic_pressure_pa", max_dynamic_pressure_pa, "> 0"};
  if (!angle_up_to_90_deg(max_angle_of_attack_rad)) {
    return FieldViolation{"max_angle_of_attack_rad", max_angle_of_attack_rad, "in (0, 90] deg"};
  }
  if (!positive(angle_of_attack_ceiling_m)) {
    return FieldViolation{"angle_of_attack_ceiling_m", angle_of_attack_ceiling_m, "> 0"};
  }
  if (!positive(max_q_alpha_pa_rad)) return FieldViolation{"max_q_alpha_pa_rad", max_q_alpha_pa_rad, "> 0"};
  return std::nullopt;
}

void StructuralLimits::validate() const { throw_if_violated(violation()); }

}  // namespace theo
