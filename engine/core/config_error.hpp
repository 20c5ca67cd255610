#pragma once
/// The one exception type for invalid configuration (study values, tables, options). Thrown only
/// while building immutable configuration, never in the flight hot path. The study loader adds the
/// file and key path; the CLI maps it to exit code 2.
#include <stdexcept>
#include <string>

namespace theo {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace theo
