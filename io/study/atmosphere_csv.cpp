#include "io/study/atmosphere_csv.hpp"

#include "io/study/csv_table.hpp"

namespace theo {

TableAtmosphere read_table_atmosphere(const std::filesystem::path& file) {
  const CsvTable t =
      read_csv(file, {"altitude_m", "density_kg_m3", "pressure_pa", "temperature_k"});
  return TableAtmosphere(t.column("altitude_m"), t.column("density_kg_m3"), t.column("pressure_pa"),
                         t.column("temperature_k"), file.string());
}

}  // namespace theo
