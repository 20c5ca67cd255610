#pragma once
/// Tabular atmosphere from a CSV file (thesis §2.4.4 atmosphere.dat, in CSV form): required columns
/// altitude_m [m, geometric], density_kg_m3 [kg/m^3], pressure_pa [Pa], temperature_k [K]; extra
/// columns are ignored. Example: studies/atmosphere/us76_1976.csv.
#include <filesystem>

#include "engine/models/atmosphere_table.hpp"

namespace theo {

/// Throws ConfigError naming the file for any CSV or table-validation error.
TableAtmosphere read_table_atmosphere(const std::filesystem::path& file);

}  // namespace theo
