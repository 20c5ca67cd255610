#pragma once
/// A tabular atmosphere (thesis §2.4.4, atmosphere.dat): density, pressure and temperature vs
/// geometric altitude, linearly interpolated with a hinted index search (thesis §2.7), clamped at
/// the table ends. Speed of sound from temperature (ideal gas, US76 gamma, R* and M0).
#include <cstddef>
#include <vector>

#include "engine/models/atmosphere_state.hpp"
#include "engine/core/table1d.hpp"

namespace theo {

class TableAtmosphere {
 public:
  /// Columns share one altitude grid [m]; throws ConfigError (naming `what`) if it is empty,
  /// not strictly increasing, non-finite, or has negative density/pressure or non-positive T.
  TableAtmosphere(const std::vector<double>& altitude_m, const std::vector<double>& density_kg_m3,
                  const std::vector<double>& pressure_pa, const std::vector<double>& temperature_k,
                  const std::string& what);

  /// Air at geometric altitude `altitude_m` [m]; `hint` is the caller's cursor into the table.
  AtmosphereState at(double altitude_m, std::size_t& hint) const;
  /// d(density)/d(altitude) of the linear interpolant [kg/m^4] (0 outside the table: clamped).
  double density_gradient_kg_m4(double altitude_m, std::size_t& hint) const {
    return density_.slope(altitude_m, hint);
  }
  /// d(speed of sound)/d(altitude) of the interpolant [1/s]: c / (2 T) dT/dz (0 outside: clamped).
  double sound_speed_gradient_1_s(double altitude_m, std::size_t& hint) const;

 private:
  Table1D density_;
  Table1D pressure_;
  Table1D temperature_;
};

}  // namespace theo
