#pragma once
/// The errors a user can fix, which the CLI reports and ends with exit code 2: InputError and its
/// kinds. ConfigError: invalid configuration (study values, tables, options), thrown only while
/// building immutable configuration, never in the flight hot path; the study loader adds the file
/// and key path. hdf5::H5Error (io/hdf5/hdf5_error.hpp): a file that cannot be read or written
/// (an unwritable path, a full disk, a file that is not THEO's).
#include <stdexcept>
#include <string>

namespace theo {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ConfigError : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace theo
