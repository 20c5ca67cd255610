#pragma once
/// The success-tolerance options `theo filter` and `theo intersect` share: --altitude-tol,
/// --velocity-tol, --fpa-tol-deg, each overriding the recorded study's [tolerances] value, checked
/// with the same ranges as the study loader, their help naming the thesis defaults of
/// SuccessTolerances.
#include <CLI/CLI.hpp>
#include <optional>

#include "engine/models/mission.hpp"

namespace theo::cli {

/// What the command line overrides (unset: the study's value stays).
struct ToleranceOverrides {
  std::optional<double> altitude_fraction;  ///< --altitude-tol, fraction of the target altitude
  std::optional<double> velocity_fraction;  ///< --velocity-tol, fraction of circular speed
  std::optional<double> fpa_deg;            ///< --fpa-tol-deg [deg]

  bool any() const { return altitude_fraction || velocity_fraction || fpa_deg; }
  /// `tol` with the given overrides applied (SI inside: the angle in rad).
  SuccessTolerances applied_to(SuccessTolerances tol) const;
};

/// Adds the three options to `cmd`, storing into `into` (which must outlive the parse).
void add_tolerance_options(CLI::App& cmd, ToleranceOverrides& into);

}  // namespace theo::cli
