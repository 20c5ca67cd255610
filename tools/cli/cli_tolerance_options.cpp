#include "tools/cli/cli_tolerance_options.hpp"

#include <string>

#include "engine/core/number_text.hpp"
#include "engine/core/units.hpp"
#include "tools/cli/cli_format.hpp"
#include "tools/cli/cli_validators.hpp"

namespace theo::cli {

namespace {

/// Checks an option's value by SuccessTolerances' own violation(), so the ranges are stated once
/// (engine/models/mission.cpp): `into` puts the value into default tolerances; the message is
/// CLI11's "--fpa-tol-deg: value 95 must be in (0, 90] deg".
template <class Into>
CLI::Validator tolerance_check(Into into) {
  return finite_number_check(
      [into](double value) {
        SuccessTolerances tol;
        into(tol, value);
        const auto v = tol.violation();
        return v ? std::string(v->constraint) : std::string();
      },
      "");
}

}  // namespace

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
      ->check(tolerance_check([](SuccessTolerances& t, double x) { t.altitude_fraction = x; }));
  cmd.add_option("--velocity-tol", into.velocity_fraction,
                 "inertial speed tolerance, fraction of circular speed (thesis: " +
                     number_text(thesis.velocity_fraction) + ")")
      ->check(tolerance_check([](SuccessTolerances& t, double x) { t.velocity_fraction = x; }));
  cmd.add_option("--fpa-tol-deg", into.fpa_deg,
                 "inertial flight-path-angle tolerance [deg] (thesis: " +
                     fixed_text(thesis.flight_path_angle_rad * units::kDegPerRad, 1) + ")")
      ->check(tolerance_check([](SuccessTolerances& t, double x) { t.flight_path_angle_rad = x * units::kRadPerDeg; }));
}

}  // namespace theo::cli
