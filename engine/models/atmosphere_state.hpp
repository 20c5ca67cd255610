#pragma once
/// The state of the air at one point, SI units.
namespace theo {

struct AtmosphereState {
  double temperature_k = 0.0;       ///< kinetic temperature [K]
  double pressure_pa = 0.0;         ///< static pressure [Pa]
  double density_kg_m3 = 0.0;       ///< mass density [kg/m^3]
  double speed_of_sound_m_s = 0.0;  ///< sqrt(gamma R T / M0) [m/s]
};

}  // namespace theo
