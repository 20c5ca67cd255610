#pragma once
/// CLI11 validators with short messages; CLI11 prefixes them with the option name, e.g.
/// "--payload: value -1 must be > 0". Failures are parse errors: exit code 2.
#include <CLI/CLI.hpp>
#include <cmath>
#include <string>
#include <utility>

namespace theo::cli {

/// A finite number whose range `broken(value)` checks: it returns the constraint the value breaks
/// ("in (0, 1)"), or "" when it is in range. `description` is CLI11's text for the help.
template <class Broken>
CLI::Validator finite_number_check(Broken broken, std::string description) {
  return CLI::Validator(
      [broken](std::string& text) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value)) {
          return "value " + text + " is not a finite number";
        }
        const std::string constraint = broken(value);
        return constraint.empty() ? std::string() : "value " + text + " must be " + constraint;
      },
      std::move(description));
}

namespace detail {
inline CLI::Validator number_check(bool (*ok)(double), const char* constraint) {
  return finite_number_check([ok, constraint](double v) { return ok(v) ? std::string() : std::string(constraint); },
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
