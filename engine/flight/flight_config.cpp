#include "engine/flight/flight_config.hpp"

namespace theo {

std::optional<FieldViolation> FlightConfig::violation() const {
  if (integrator.relative_tolerance_after_boosters && !vehicle.boosters) {
    return FieldViolation{"integrator.relative_tolerance_after_boosters", *integrator.relative_tolerance_after_boosters,
                          "unset: the vehicle has no boosters to separate"};
  }
  return std::nullopt;
}

void FlightConfig::validate() const { throw_if_violated(violation()); }

}  // namespace theo
