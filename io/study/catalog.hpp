#pragma once
/// The engine and solid-motor catalogs (studies/catalog/*.toml), read strictly: every entry's
/// numbers are validated and its thrust curve loaded, errors name the catalog file and key.
#include <filesystem>
#include <map>
#include <string>
#include <toml++/toml.h>

#include "engine/models/propulsion.hpp"

namespace theo {

struct Catalog {
  std::map<std::string, LiquidEngineSpec> engines;
  std::map<std::string, SolidMotorSpec> boosters;
  std::filesystem::path engines_file, boosters_file;
};

/// Reads the liquid-engine catalog `[engines."NAME"]` tables.
std::map<std::string, LiquidEngineSpec> read_engine_catalog(const std::filesystem::path& file);
/// Reads the solid-motor catalog `[boosters."NAME"]` tables and their thrust curves.
std::map<std::string, SolidMotorSpec> read_booster_catalog(const std::filesystem::path& file);

/// Parses a TOML file, turning syntax errors into ConfigError "<file>:<line>:<col>: <what>".
toml::table parse_toml_file(const std::filesystem::path& file);

}  // namespace theo
