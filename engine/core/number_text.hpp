#pragma once
/// THEO's one number formatter: every number a command prints, a message names or a text file
/// (CSV, JSON, attribute) holds is written by one of these.
///   number_text   the shortest text that reads back as the same double ("10300", "0.06", "1e+30",
///                 "0.1" rather than "0.10000000000000001"): messages, CSV, JSON, exact values
///   fixed_text    a fixed number of decimals for tables a person reads; "-" where not finite
///                 ("inf" / "-inf" for infinities)
///   significant_text  `digits` significant digits (printf %g): short labels, and the grid text a
///                 sweep file's fingerprint is made of (17 digits, its format since version 1)
///   json_number   number_text, or null where not finite (JSON has no NaN)
///   duration_text a duration for a person: "12.3s", "4m05s", "1h02m03s"
#include <string>

namespace theo {

std::string number_text(double value);
std::string fixed_text(double value, int decimals);
std::string significant_text(double value, int digits);
std::string json_number(double value);
std::string duration_text(double seconds);
/// `value` rounded to `digits` significant decimal digits (for showing derived bounds).
double rounded_to_digits(double value, int digits);

}  // namespace theo
