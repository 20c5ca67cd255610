/// `theo atmosphere --altitude MIN:MAX:STEP [--json | --csv] [--table FILE.csv]`: prints the air
/// state at geometric altitudes [m] from MIN to MAX (included within rounding) in steps of STEP,
/// or at one altitude (`--altitude 11000`); repeated --altitude options are concatenated in order
/// (e.g. a fine grid low down and a coarse one above). Model: U.S. Standard Atmosphere 1976, or the tabular
/// atmosphere in FILE.csv. Output: an aligned table with units (default), a JSON array of objects
/// with the same keys (--json, full precision, for scripts), or a tabular-atmosphere CSV that
/// `--table` and studies read back (--csv; how studies/atmosphere/us76_1976.csv was made).
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/models/atmosphere.hpp"
#include "engine/core/config_error.hpp"
#include "io/study/atmosphere_csv.hpp"
#include "theo/version.hpp"
#include "tools/cli/cli_commands.hpp"

namespace theo::cli {
namespace {

/// Largest number of altitudes one command prints (guards against a typo'd tiny STEP).
constexpr double kMaxRows = 1.0e7;

struct AtmosphereOptions {
  std::vector<std::string> altitudes;  ///< each MIN:MAX:STEP or a single value [m]
  std::string table;     ///< tabular atmosphere CSV; empty for US76
  bool json = false;
  bool csv = false;
};

double parse_altitude(std::string_view text, std::string_view part, std::string_view spec) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
    throw ConfigError("--altitude '" + std::string(spec) + "': " + std::string(part) + " '" +
                      std::string(text) + "' is not a finite number of metres");
  }
  return value;
}

/// The altitudes [m] of MIN:MAX:STEP (or a single value), MAX included within 1e-9 of a step.
std::vector<double> altitude_grid(const std::string& spec) {
  std::vector<std::string_view> parts;
  std::string_view rest = spec;
  for (auto colon = rest.find(':'); colon != std::string_view::npos; colon = rest.find(':')) {
    parts.push_back(rest.substr(0, colon));
    rest.remove_prefix(colon + 1);
  }
  parts.push_back(rest);
  if (parts.size() == 1) return {parse_altitude(parts[0], "value", spec)};
  if (parts.size() != 3) {
    throw ConfigError("--altitude '" + spec + "': expected MIN:MAX:STEP or a single altitude [m]");
  }
  const double min_m = parse_altitude(parts[0], "MIN", spec);
  const double max_m = parse_altitude(parts[1], "MAX", spec);
  const double step_m = parse_altitude(parts[2], "STEP", spec);
  if (!(step_m > 0.0)) throw ConfigError("--altitude '" + spec + "': STEP must be > 0");
  if (min_m > max_m) throw ConfigError("--altitude '" + spec + "': MIN must be <= MAX");
  const double steps = std::floor((max_m - min_m) / step_m + 1e-9);
  if (!(steps < kMaxRows)) {
    throw ConfigError("--altitude '" + spec + "': " + std::to_string(steps + 1) +
                      " altitudes: expected at most " + std::to_string(static_cast<long>(kMaxRows)));
  }
  std::vector<double> grid;
  grid.reserve(static_cast<std::size_t>(steps) + 1);
  for (long i = 0; i <= static_cast<long>(steps); ++i) grid.push_back(min_m + static_cast<double>(i) * step_m);
  return grid;
}

std::string line(const char* format, double z, const AtmosphereState& s, bool with_sound) {
  char buf[256];
  if (with_sound) {
    std::snprintf(buf, sizeof buf, format, z, s.temperature_k, s.pressure_pa, s.density_kg_m3,
                  s.speed_of_sound_m_s);
  } else {
    std::snprintf(buf, sizeof buf, format, z, s.density_kg_m3, s.pressure_pa, s.temperature_k);
  }
  return buf;
}

int run(const AtmosphereOptions& o) {
  std::vector<double> grid;
  std::string altitude_args;  // the options as typed, for the CSV's provenance comment
  for (const auto& spec : o.altitudes) {
    const std::vector<double> part = altitude_grid(spec);
    grid.insert(grid.end(), part.begin(), part.end());
    altitude_args += " --altitude " + spec;
  }
  const AtmosphereModel model =
      o.table.empty() ? AtmosphereModel(Us76Atmosphere{}) : AtmosphereModel(read_table_atmosphere(o.table));
  std::string out;
  std::size_t hint = 0;
  if (o.json) {
    out += "[\n";
    for (std::size_t i = 0; i < grid.size(); ++i) {
      out += line("  {\"altitude_m\": %.17g, \"temperature_K\": %.17g, \"pressure_Pa\": %.17g, "
                  "\"density_kg_m3\": %.17g, \"speed_of_sound_m_s\": %.17g}",
                  grid[i], model.at(grid[i], hint), true);
      out += (i + 1 < grid.size()) ? ",\n" : "\n";
    }
    out += "]\n";
  } else if (o.csv) {
    out += "# Tabular atmosphere written by theo " + std::string(kEngineVersion) + ": " +
           (o.table.empty() ? std::string("U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562), "
                                          "THEO's Us76Atmosphere model (engine/models/atmosphere_us76.cpp)")
                            : "tabular atmosphere " + o.table) +
           "\n# Command: theo atmosphere" + altitude_args + " --csv" +
           (o.table.empty() ? "" : " --table " + o.table) +
           "\n# Geometric altitude [m], density [kg/m^3], pressure [Pa], kinetic temperature [K]\n"
           "altitude_m,density_kg_m3,pressure_pa,temperature_k\n";
    for (const double z : grid) out += line("%.10g,%.9e,%.9e,%.9g\n", z, model.at(z, hint), false);
  } else {
    char header[256];
    std::snprintf(header, sizeof header, "%14s %14s %16s %16s %19s\n", "altitude_m", "temperature_K",
                  "pressure_Pa", "density_kg_m3", "speed_of_sound_m_s");
    out += header;
    for (const double z : grid) out += line("%14.3f %14.4f %16.6e %16.6e %19.4f\n", z, model.at(z, hint), true);
  }
  std::cout << out << std::flush;
  return std::cout ? 0 : 1;
}

}  // namespace

void register_atmosphere(CLI::App& app, Action& action) {
  auto options = std::make_shared<AtmosphereOptions>();
  CLI::App* cmd = app.add_subcommand(
      "atmosphere", "Print the atmosphere (US76, or a tabular CSV) at geometric altitudes");
  cmd->add_option("--altitude", options->altitudes,
                  "Geometric altitudes [m]: MIN:MAX:STEP (MAX included) or a single value; "
                  "repeat to concatenate grids")
      ->required()
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--table", options->table,
                  "Tabular atmosphere CSV (columns altitude_m, density_kg_m3, pressure_pa, "
                  "temperature_k) instead of US76");
  CLI::Option* json = cmd->add_flag("--json", options->json, "Print a JSON array of objects");
  cmd->add_flag("--csv", options->csv, "Print a tabular-atmosphere CSV (readable by --table)")
      ->excludes(json);
  cmd->callback([options, &action] { action = [options] { return run(*options); }; });
}

}  // namespace theo::cli
