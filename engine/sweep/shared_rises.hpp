#pragma once
/// A sweep task's SharedRise per vehicle: the cases of a grid that agree on every axis but those
/// whose parameter first changes the pitch program (engine/design/design_parameters.hpp,
/// FirstChanged::PitchProgram) fly the same
/// vertical rise, so each task flies it once per such combination and every case on from its
/// last breakpoint before the case's first pitch event. Results are fly()'s bit for bit, so
/// which task flies which case changes nothing.
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "engine/flight/flight_config.hpp"
#include "engine/flight/flight_result.hpp"
#include "engine/flight/shared_rise.hpp"
#include "engine/design/design_space.hpp"

namespace theo {

/// Most combinations of the other axes a task keeps a rise for (each a configuration and about ten
/// flight states, ~40 kB): beyond it, cases are flown on their own.
inline constexpr std::size_t kMaxSharedRises = 1024;

class SharedRises {
 public:
  /// Shares where the grid of `space` (every dimension a sweep axis) has a pitch-program axis of
  /// more than one value and at most kMaxSharedRises combinations of its other axes; otherwise
  /// every case is flown on its own.
  explicit SharedRises(const DesignSpace& space);

  /// fly(config) for the case whose axis values are `values` (config already configured with them).
  FlightResult fly(const FlightConfig& config, const std::vector<double>& values);

 private:
  std::vector<std::size_t> other_axes_;  ///< the axes that change the flight from ignition
  bool sharing_ = false;
  /// By the bit patterns of the values on other_axes_ (so 0 and -0 are different vehicles).
  std::map<std::vector<std::uint64_t>, std::unique_ptr<SharedRise>> rises_;
  std::vector<std::uint64_t> key_;  ///< scratch
};

}  // namespace theo
