#pragma once
/// Study files (TOML, human-written) → immutable FlightConfig. See studies/validation/validation.toml
/// for the annotated format. Every value is checked up front; every error names the file, the key
/// path, the value and what was expected; unknown keys are errors.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <toml++/toml.h>
#include <vector>

#include "engine/flight/flight_config.hpp"
#include "engine/flight/flight_history.hpp"

namespace theo {

struct Study {
  std::filesystem::path file;
  std::string text;        ///< the study file exactly as read (provenance; see resolved_text)
  std::vector<std::string> overrides;  ///< the --set assignments applied, in order
  toml::table resolved;    ///< the study table after overrides
  std::string name;
  std::string description;
  FlightConfig flight;
  OutputOptions output;    ///< [output]
  /// [sweep.axes] keys (as written) that come from a base study, and its file.
  std::map<std::string, std::filesystem::path> inherited_axes;
  /// Values the loader accepts but a study rarely means (io/study/study_schema.hpp), and inherited
  /// axes swept beside the study's own: "FILE: KEY = VALUE: implausible: WHY". The command prints them.
  std::vector<std::string> warnings;
};

/// Reads and validates `file`. A study may name a base study (`[study] base = "other.toml"`,
/// relative to it): the base is read first and this file's tables merge over it key by key
/// (arrays and values replace). File paths in every file resolve relative to that file. Then
/// `overrides` are applied ("key.path=value", TOML value syntax;
/// a bare word is taken as a string; array elements as `pitch.secondary[2].rate_deg_s`).
/// The `[sweep]` table, if present, is kept in `resolved` for the sweep engine and not read here.
Study load_study(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

/// The resolved study (bases merged, overrides applied, paths absolute) as TOML text: what the
/// flights used, recorded in every output file and enough to rebuild the study exactly.
std::string resolved_text(const Study& study);

/// Builds the FlightConfig from a (resolved) study table; `file` is used for messages and for
/// resolving relative paths.
Study build_study(toml::table table, const std::filesystem::path& file);

/// Applies one "key.path=value" assignment to `table`; throws ConfigError naming `file` on a
/// malformed assignment or a path that crosses a non-table.
void apply_override(toml::table& table, const std::string& assignment, const std::filesystem::path& file);

}  // namespace theo
