#pragma once
/// The one registry of design parameters: the study keys that a sweep axis, an optimizer variable
/// or any other programmatic caller may vary, each with its units, whether it is an integer, the
/// constraint the study loader applies to it, and how to read and apply it on a FlightConfig.
/// The study loader's checks, `[sweep]` axes and `[optimize]` variables all come here, so a key is
/// described, checked and applied in exactly one place.
#include <string>
#include <vector>

#include "engine/flight/flight_config.hpp"

namespace theo {

/// One design parameter, bound to a configuration shape (which stages, boosters and secondary
/// pitch events exist). Copyable, thread-safe to use from any number of tasks.
struct DesignParameter {
  std::string key;     ///< canonical study key path, e.g. "pitch.secondary[3].rate_deg_s"
  std::string units;   ///< units of the value as the study writes it ("s", "deg/s", "kg", "1")
  bool integer = false;
  /// Smallest and largest admissible value (in study units); `lower_open`/`upper_open` exclude
  /// the bound itself (e.g. a propellant mass must be > 0).
  double lower = -1e300;
  double upper = 1e300;
  bool lower_open = false;
  bool upper_open = false;

  /// The value as the study writes it (deg/s, not rad/s) in `config`.
  double (*read)(const FlightConfig& config, const DesignParameter& self) = nullptr;
  /// Sets the value (study units) in `config`; inert masses given as fractions follow.
  void (*write)(FlightConfig& config, const DesignParameter& self, double value) = nullptr;
  int index = 0;  ///< stage number (1, 2) or secondary pitch event index the accessors use

  /// True where `value` satisfies the integer rule and the bounds.
  bool admits(double value) const;
  /// The constraint as text: ">= 0", "> 0", "in (0, 1.2]", "an integer >= 1".
  std::string constraint() const;
  double value_in(const FlightConfig& config) const { return read(config, *this); }
  void apply(FlightConfig& config, double value) const { write(config, *this, value); }
};

/// The canonical key path of `key`: the thesis's five variables have the aliases pitch_start_s,
/// pitch_length_s, pitch_rate_deg_s, stage1_propellant_kg and stage2_propellant_kg.
std::string canonical_design_key(const std::string& key);

/// True for a key of the pitch program (`pitch.primary.*`, `pitch.secondary[i].*`; canonical form):
/// flights that differ only in such keys rise alike until their first pitch event (SharedRise).
bool is_pitch_program_key(const std::string& canonical_key);

/// The parameter for `key` (alias or canonical) on configurations shaped like `base`. Throws
/// ConfigError "<where>: <why>" when the key names no design parameter, or a stage, booster set or
/// pitch event `base` does not have.
DesignParameter find_design_parameter(const std::string& key, const FlightConfig& base,
                                      const std::string& where);

/// The rule for `key` (alias or canonical; a secondary event's index is not range-checked): its
/// units, integer rule and bounds, with no accessors (`read`/`write` are null). The study loader
/// checks each design key's value with it while it reads the study, before the configuration whose
/// shape find_design_parameter needs exists. `key` must name a design parameter (std::logic_error
/// otherwise: a caller's bug, not bad input).
DesignParameter design_parameter_rule(const std::string& key);

/// Every design key with its units, for messages and documentation.
std::vector<std::string> design_parameter_list();

}  // namespace theo
