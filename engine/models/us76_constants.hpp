#pragma once
/// Defining constants of the U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562, Table 2 and §1.2),
/// shared by every atmosphere model so that derived quantities (density, speed of sound) agree.
#include <cmath>

#include "engine/core/units.hpp"

namespace theo::us76 {

/// Universal gas constant R* [J/(kmol K)] (the standard's value, not CODATA).
inline constexpr double kGasConstant_J_kmol_K = 8314.32;
/// Sea-level mean molecular weight M0 [kg/kmol].
inline constexpr double kMolarMass0_kg_kmol = 28.9644;
/// Ratio of specific heats of air, gamma [-].
inline constexpr double kGamma = 1.40;
/// Effective Earth radius r0 [m] used for geopotential altitude at 45 deg N.
inline constexpr double kEarthRadius_m = 6356766.0;
/// Standard gravity g0 [m/s^2] (also the geopotential metre's definition, m' = m^2/s^2 / g0).
inline constexpr double kGravity_m_s2 = units::kStandardGravity_m_s2;
/// gamma R* / M0 [m^2/(s^2 K)]: a^2 per kelvin.
inline constexpr double kSoundSpeedSquaredPerKelvin_m2_s2_K =
    kGamma * kGasConstant_J_kmol_K / kMolarMass0_kg_kmol;

/// Speed of sound [m/s] at temperature `temperature_k` [K]: a = sqrt(gamma R* T / M0), the
/// standard's definition (Eq. 50, with molecular-scale temperature; above 86 km and in tables we
/// apply it to the kinetic temperature, see atmosphere_us76.cpp).
inline double speed_of_sound_m_s(double temperature_k) {
  return std::sqrt(kSoundSpeedSquaredPerKelvin_m2_s2_K * temperature_k);
}

}  // namespace theo::us76
