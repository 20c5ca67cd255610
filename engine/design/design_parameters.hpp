#pragma once
/// The one registry of design parameters: the study keys a sweep axis, an optimizer variable or any
/// other design space may vary. One table (design_parameters.cpp) states, for each key, its units,
/// its admissible values (the owning type's ValueRange, so the study loader, sweeps and the
/// optimizer check the same range), which phase of a flight it first changes (what the shared
/// vertical rises of a sweep need), and how it is read and set on a FlightConfig. The list of keys
/// in messages and documentation is made from the same table. Values are in the key's study units
/// (deg/s, kg); the configuration holds SI.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/value_range.hpp"
#include "engine/flight/flight_config.hpp"

namespace theo {

/// The first phase of a flight a parameter changes. Flights that differ only in parameters of
/// the pitch program fly the same vertical rise up to their first pitch event (SharedRise).
enum class FirstChanged {
  Ignition,      ///< the vehicle, target or site: every flight differs from ignition on
  PitchProgram,  ///< a pitch event: flights agree until the first pitch event starts
};

struct DesignParameterRow;  // one row of the registry (design_parameters.cpp)

/// One design parameter of a configuration shape (which stages, boosters and secondary pitch
/// events exist). Copyable, immutable, thread-safe. Setting it on a configuration is the design
/// space's business (engine/design/design_space.hpp, DesignSpace::configure): nothing else writes
/// design values into configurations.
class DesignParameter {
 public:
  /// Canonical key path, e.g. "pitch.secondary[3].rate_deg_s".
  const std::string& key() const { return key_; }
  /// Units of the value as the study writes it ("s", "deg/s", "kg", "1").
  std::string_view units() const;
  bool integer() const { return range().integer; }
  /// The admissible values in study units (its text: "> 0", "in (0, 1.2]", "an integer >= 1").
  ValueRange range() const;
  bool admits(double value) const { return range().admits(value); }
  std::string constraint() const { return range().text(); }
  FirstChanged first_changed() const;
  /// The value as the study writes it (deg/s, not rad/s) in `config`.
  double value_in(const FlightConfig& config) const;

 private:
  friend class DesignSpace;
  friend DesignParameter find_design_parameter(const std::string&, const FlightConfig&, const std::string&);
  friend DesignParameter design_parameter_rule(const std::string&);
  friend std::vector<std::string> design_parameter_list();
  DesignParameter(const DesignParameterRow* row, int index, std::string key)
      : row_(row), index_(index), key_(std::move(key)) {}
  /// Sets the value (study units) in `config`; inert masses given as fractions follow.
  void apply(FlightConfig& config, double value) const;

  const DesignParameterRow* row_;
  int index_;  ///< stage number (1, 2) or secondary pitch event index (-1: the primary event)
  std::string key_;
};

/// The canonical key path of `key`: the thesis's five variables have the aliases pitch_start_s,
/// pitch_length_s, pitch_rate_deg_s, stage1_propellant_kg and stage2_propellant_kg.
std::string canonical_design_key(const std::string& key);

/// The parameter for `key` (alias or canonical) on configurations shaped like `shape`. Throws
/// ConfigError "<where>: <why>" when the key names no design parameter, or a stage, booster set or
/// pitch event `shape` does not have.
DesignParameter find_design_parameter(const std::string& key, const FlightConfig& shape, const std::string& where);

/// The parameter for `key` (alias or canonical) as a rule only, bound to no shape (a secondary
/// event's index is not range-checked): its units, range and phase, for checking a study value
/// before the configuration exists; value_in must not be called on it. `key` must name a design
/// parameter (std::logic_error otherwise: a caller's bug, not bad input).
DesignParameter design_parameter_rule(const std::string& key);

/// True when `key` (alias or canonical) names a design parameter of some shape.
bool is_design_key(const std::string& key);

/// One line per registry row: "pitch.secondary[i].rate_deg_s [deg/s] finite (alias ...)": what
/// can be swept or optimized, for messages and the study reference.
std::vector<std::string> design_parameter_list();

}  // namespace theo
