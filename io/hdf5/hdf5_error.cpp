#include "io/hdf5/hdf5_error.hpp"

#include <hdf5.h>

#include <vector>

namespace theo::hdf5 {

namespace {

std::string compose(const std::string& file, const std::string& object,
                    const std::string& operation, const std::string& detail) {
  std::string text = file + ": " + object + ": " + operation + " failed";
  if (!detail.empty()) text += ": " + detail;
  return text;
}

/// H5Ewalk2 callback: collects each stack entry's description, innermost first (upward walk).
herr_t collect(unsigned /*n*/, const H5E_error2_t* entry, void* out) {
  if (entry->desc != nullptr && *entry->desc != '\0')
    static_cast<std::vector<std::string>*>(out)->emplace_back(entry->desc);
  return 0;
}

/// HDF5's low-level messages embed the OS reason ("..., errno = 28, error message = 'No space
/// left on device', buf = ..."); that reason is what a user needs, so keep only it when present.
std::string reason(const std::string& desc) {
  const std::string marker = "error message = '";
  const std::size_t begin = desc.find(marker);
  if (begin != std::string::npos) {
    const std::size_t start = begin + marker.size();
    const std::size_t end = desc.find('\'', start);
    if (end != std::string::npos) return desc.substr(start, end - start);
  }
  std::string flat = desc;
  for (char& c : flat)
    if (c == '\n') c = ' ';
  return flat;
}

}  // namespace

H5Error::H5Error(std::string file, std::string object, std::string operation, std::string detail)
    : InputError(compose(file, object, operation, detail)),
      file_(std::move(file)),
      object_(std::move(object)),
      operation_(std::move(operation)),
      detail_(std::move(detail)) {}

namespace detail {

void quiet_hdf5_errors() {
  static const bool done = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)done;
}

void throw_h5_error(const std::string& file, const std::string& object,
                    const std::string& operation) {
  std::vector<std::string> messages;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, collect, &messages);
  H5Eclear2(H5E_DEFAULT);
  throw H5Error(file, object, operation, messages.empty() ? std::string{} : reason(messages.front()));
}

}  // namespace detail
}  // namespace theo::hdf5
