#pragma once
/// CLI11 validators with short messages; CLI11 prefixes them with the option name, e.g.
/// "--payload: value -1 must be > 0". Failures are parse errors: exit code 2.
#include <CLI/CLI.hpp>
#include <cmath>
#include <string>

namespace theo::cli {

namespace detail {
inline CLI::Validator number_check(bool (*ok)(double), const char* constraint) {
  return CLI::Validator(
      [ok, constraint](std::string& text) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value)) {
          return "value " + text + " is not a finite number";
        }
        return ok(value) ? std::string() : "value " + text + " must be " + constraint;
      },
      constraint);
}
}  // namespace detail

/// Finite and > 0.
inline CLI::Validator positive_value() {
  return detail::number_check([](double x) { return x > 0.0; }, "> 0");
}
/// Finite and >= 0.
inline CLI::Validator non_negative_value() {
  return detail::number_check([](double x) { return x >= 0.0; }, ">= 0");
}
/// In [0, 1].
inline CLI::Validator unit_fraction() {
  return detail::number_check([](double x) { return x >= 0.0 && x <= 1.0; }, "in [0, 1]");
}
/// In [0, 1): an inert fraction of a stage that can still carry propellant.
inline CLI::Validator inert_fraction_value() {
  return detail::number_check([](double x) { return x >= 0.0 && x < 1.0; }, "in [0, 1)");
}
/// In (0, 1): an inert fraction for the Lagrange optimum (ln ε must be finite).
inline CLI::Validator open_unit_fraction() {
  return detail::number_check([](double x) { return x > 0.0 && x < 1.0; }, "in (0, 1)");
}

}  // namespace theo::cli
