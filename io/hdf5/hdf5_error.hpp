#pragma once
/// The one exception type for HDF5 failures, and the helpers that raise it. Every message names the
/// file, the object inside it and the operation ("results.h5: /cases/altitude_m: extend to 1024
/// rows failed"), followed by the innermost message of HDF5's error stack when it has one
/// ("...: No space left on device"), so a user can act on it without a debugger.
#include <stdexcept>
#include <string>

#include "engine/core/config_error.hpp"

namespace theo::hdf5 {

class H5Error : public InputError {
 public:
  /// `file`: path as given by the caller; `object`: HDF5 path ("/cases/altitude_m", "/" for the
  /// file itself); `operation`: what failed, without "failed"; `detail`: HDF5's reason, may be empty.
  H5Error(std::string file, std::string object, std::string operation, std::string detail);

  const std::string& file() const noexcept { return file_; }
  const std::string& object() const noexcept { return object_; }
  const std::string& operation() const noexcept { return operation_; }
  const std::string& detail() const noexcept { return detail_; }

 private:
  std::string file_;
  std::string object_;
  std::string operation_;
  std::string detail_;
};

namespace detail {

/// Turns off HDF5's automatic printing of its error stack to stderr (once per process): failures
/// reach the user as H5Error instead. Called by every File entry point, before any other HDF5 call.
void quiet_hdf5_errors();

/// Throws H5Error for a failure that just happened, with the innermost message of HDF5's current
/// error stack as detail. Call it right after the failing HDF5 call (the next call clears the stack).
[[noreturn]] void throw_h5_error(const std::string& file, const std::string& object,
                                 const std::string& operation);

}  // namespace detail
}  // namespace theo::hdf5
