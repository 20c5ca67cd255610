#include "tools/cli_tolerance_options.hpp"

#include <string>

#include "engine/core/number_text.hpp"
#include "engine/core/units.hpp"
#include "tools/cli_format.hpp"
#include "tools/cli_validators.hpp"

namespace theo::cli {

SuccessTolerances ToleranceOverrides::applied_to(SuccessTolerances tol) const {
  if (altitude_fraction) tol.altitude_fraction = *altitude_fraction;
  if (velocity_fraction) tol.velocity_fraction = *velocity_fraction;
  if (fpa_deg) tol.flight_path_angle_rad = *fpa_deg * units::kRadPerDeg;
  return tol;
}

void add_tolerance_options(CLI::App& cmd, ToleranceOverrides& into) {
  const SuccessTolerances thesis;  // the recorded study's tolerances apply unless overridden
  cmd.add_option("--altitude-tol", into.altitude_fraction,
                 "altitude tolerance, fraction of the target altitude (thesis: " +
                     number_text(thesis.altitude_fraction) + ")")
      ->check(tolerance_fraction());
  cmd.add_option("--velocity-tol", into.velocity_fraction,
                 "inertial speed tolerance, fraction of circular speed (thesis: " +
                     number_text(thesis.velocity_fraction) + ")")
      ->check(tolerance_fraction());
  cmd.add_option("--fpa-tol-deg", into.fpa_deg,
                 "inertial flight-path-angle tolerance [deg] (thesis: " +
                     fixed(thesis.flight_path_angle_rad * units::kDegPerRad, 1) + ")")
      ->check(fpa_tolerance_deg());
}

}  // namespace theo::cli
