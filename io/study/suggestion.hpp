#pragma once
/// "Did you mean": the known name nearest a mistyped one, for messages about an unknown study key
/// or catalog name. Names are compared after the study's synonyms are spelled out (alpha as
/// angle_of_attack, q as dynamic_pressure, fpa as flight_path_angle, aoa), by edit distance; a
/// candidate is offered only when it is close (at most a third of the name's length, and at least
/// 2 edits allowed), so a suggestion is a likely typo, not a guess.
#include <optional>
#include <string>
#include <vector>

namespace theo {

/// The candidate nearest `name`, if one is close enough.
std::optional<std::string> nearest_name(const std::string& name, const std::vector<std::string>& candidates);

/// " (did you mean \"x\"?)" for the nearest candidate, or "".
std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace theo
