#include "io/study/catalog.hpp"

#include <algorithm>

#include "engine/core/config_error.hpp"
#include "io/study/csv_table.hpp"
#include "io/files/input_path.hpp"
#include "io/study/toml_section.hpp"

namespace theo {

toml::table parse_toml_file(const std::filesystem::path& file) {
  if (const std::string why = unreadable_reason(file); !why.empty()) {
    throw ConfigError(file.string() + ": cannot read: " + why);
  }
  try {
    return toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw ConfigError(file.string() + ":" + std::to_string(e.source().begin.line) + ":" +
                      std::to_string(e.source().begin.column) + ": " + std::string(e.description()));
  }
}

std::map<std::string, LiquidEngineSpec> read_engine_catalog(const std::filesystem::path& file) {
  const toml::table root = parse_toml_file(file);
  const TomlSection top(root, file, "");
  const TomlSection engines = top.section("engines");
  top.finish();
  std::map<std::string, LiquidEngineSpec> out;
  for (const auto& [name, node] : *root["engines"].as_table()) {
    const TomlSection e = engines.section(std::string(name.str()));
    LiquidEngineSpec spec;
    spec.name = std::string(name.str());
    spec.vacuum_thrust_n = e.number("vacuum_thrust_n");
    spec.vacuum_isp_s = e.number("vacuum_isp_s");
    spec.nozzle_exit_area_m2 = e.number("nozzle_exit_area_m2");
    e.number_where("sea_level_isp_s", 0.0, is_positive, "> 0");  // informational: no type holds it
    e.string("source");
    e.finish();
    e.fail_on(spec.violation());
    out.emplace(spec.name, std::move(spec));
  }
  return out;
}

std::map<std::string, SolidMotorSpec> read_booster_catalog(const std::filesystem::path& file) {
  const toml::table root = parse_toml_file(file);
  const TomlSection top(root, file, "");
  const TomlSection boosters = top.section("boosters");
  top.finish();
  std::map<std::string, SolidMotorSpec> out;
  for (const auto& [name, node] : *root["boosters"].as_table()) {
    const TomlSection b = boosters.section(std::string(name.str()));
    SolidMotorSpec m;
    m.name = std::string(name.str());
    const auto curve_file = b.existing_file("thrust_curve");
    const CsvTable curve = read_csv(curve_file, {"time_s", "vacuum_thrust_n"});
    if (const std::size_t rows = curve.column("time_s").size(); rows < 2) {
      throw ConfigError(curve_file.string() + ": a thrust curve needs at least two rows (ignition and burnout), got " +
                        std::to_string(rows));
    }
    m.vacuum_thrust_n = Table1D(curve.column("time_s"), curve.column("vacuum_thrust_n"),
                                curve_file.string());
    for (double v : curve.column("vacuum_thrust_n")) {
      if (v < 0) throw ConfigError(curve_file.string() + ": vacuum_thrust_n must be >= 0");
    }
    if (std::find(curve.names.begin(), curve.names.end(), "mass_flow_kg_s") != curve.names.end()) {
      for (double v : curve.column("mass_flow_kg_s")) {
        if (v < 0) throw ConfigError(curve_file.string() + ": mass_flow_kg_s must be >= 0");
      }
      m.mass_flow_kg_s = Table1D(curve.column("time_s"), curve.column("mass_flow_kg_s"), curve_file.string());
    }
    if (curve.column("time_s").front() != 0.0) {
      throw ConfigError(curve_file.string() + ": time_s must start at 0 (ignition)");
    }
    m.vacuum_isp_s = b.number("vacuum_isp_s");
    m.nozzle_exit_area_m2 = b.number("nozzle_exit_area_m2");
    m.inert_mass_kg = b.number("inert_mass_kg");
    m.diameter_m = b.number("diameter_m");
    b.string("source");
    b.finish();
    b.fail_on(m.violation());
    out.emplace(m.name, std::move(m));
  }
  return out;
}

}  // namespace theo
