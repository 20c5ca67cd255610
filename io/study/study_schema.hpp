#pragma once
/// Every section and key of a study file, as data: what `theo reference` prints (and
/// docs/study_reference.md holds), each key with its kind, units, admissible values and default.
/// The ranges are the owning types' ValueRanges and the defaults the structs' own members, read
/// here, not restated; a test (tests/test_study_schema.cpp) checks that the keys are exactly those
/// the loader reads, section by section. Plausibility bounds (a value the loader accepts but a
/// launch-vehicle study almost never means, such as a target below 100 km) give warnings.
#include <optional>
#include <string>
#include <vector>

namespace theo {

struct StudyKey {
  std::string section;      ///< "vehicle.stage1|stage2", "pitch.secondary[i]", "" (the file's top level)
  std::string key;          ///< "throttle", "<design key>", ...
  std::string kind;         ///< "number", "integer", "boolean", "string", "file", "table", "one of ...", ...
  std::string units;        ///< as the study writes the value ("kg", "deg", "psf"); "" for none
  std::string range;        ///< admissible values ("> 0", "in (0, 1.2]"); "" when any of its kind
  std::string default_text; ///< "required", a value, or "" (optional, no default)
  std::string description;
};

/// The sections in file order, each key once.
const std::vector<StudyKey>& study_keys();

/// A key that names one of a few words: its words and default (none: required), from the schema
/// entry of `section`.`key` (kind "one of a, b, c"), so the loader and the reference state them once.
struct StudyChoice {
  std::vector<std::string> values;
  std::optional<std::string> fallback;
};
StudyChoice study_choice(const std::string& section, const std::string& key);

/// A value the loader admits but a study rarely means: `key` below `low` or above `high` (study
/// units) gets a warning naming `why`.
struct Plausibility {
  std::string path;  ///< key path pattern: '#' for a stage number (1|2), '[i]' for any array index
  double low, high;
  std::string why;
};
const std::vector<Plausibility>& plausibility_rules();

/// The reference as markdown: one table per section (the header of docs/study_reference.md).
std::string study_reference_markdown();

}  // namespace theo
